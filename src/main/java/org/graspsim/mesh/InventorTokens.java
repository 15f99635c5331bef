package org.graspsim.mesh;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.graspsim.core.InputFileException;
import org.graspsim.core.SourceLocation;

/**
 * The tokens of an Open Inventor ASCII file after its header line: words (names, numbers,
 * enum values), quoted strings (which may span lines, with backslash escapes), braces and
 * brackets. Commas and whitespace separate tokens; '#' starts a comment to the end of the line.
 */
final class InventorTokens {
    /** Token kinds. */
    enum Kind { WORD, STRING, OPEN_BRACE, CLOSE_BRACE, OPEN_BRACKET, CLOSE_BRACKET, END }

    /** One token with its 1-based position. */
    record Token(Kind kind, String text, int line, int column) {}

    private final Path file;
    private final List<Token> tokens;
    private int pos;

    private InventorTokens(Path file, List<Token> tokens) {
        this.file = file;
        this.tokens = tokens;
    }

    /**
     * Tokenizes text that starts on a given line.
     *
     * @param file the file, for messages
     * @param text the text after the header line
     * @param firstLine the line number of the text's first character
     * @return the tokens, ending with an END token
     */
    static InventorTokens of(Path file, String text, int firstLine) {
        List<Token> out = new ArrayList<>();
        int line = firstLine;
        int lineStart = 0;
        int i = 0;
        int n = text.length();
        while (i < n) {
            char c = text.charAt(i);
            if (c == '\n' || c == '\r') {
                i += c == '\r' && i + 1 < n && text.charAt(i + 1) == '\n' ? 2 : 1;
                line++;
                lineStart = i;
            } else if (c <= ' ' || c == ',') {
                i++;
            } else if (c == '#') {
                while (i < n && text.charAt(i) != '\n' && text.charAt(i) != '\r') {
                    i++;
                }
            } else if (c == '{' || c == '}' || c == '[' || c == ']') {
                Kind k = c == '{' ? Kind.OPEN_BRACE : c == '}' ? Kind.CLOSE_BRACE
                        : c == '[' ? Kind.OPEN_BRACKET : Kind.CLOSE_BRACKET;
                out.add(new Token(k, String.valueOf(c), line, i - lineStart + 1));
                i++;
            } else if (c == '"') {
                int startLine = line;
                int startCol = i - lineStart + 1;
                StringBuilder s = new StringBuilder();
                i++;
                while (true) {
                    if (i >= n) {
                        throw new InputFileException(new SourceLocation(file, startLine, startCol),
                                "unterminated string; expected a closing '\"'");
                    }
                    char d = text.charAt(i);
                    if (d == '"') {
                        i++;
                        break;
                    }
                    if (d == '\\' && i + 1 < n) {
                        d = text.charAt(++i);
                    }
                    if (d == '\n' || (d == '\r' && (i + 1 >= n || text.charAt(i + 1) != '\n'))) {
                        line++;
                        lineStart = i + 1;
                    }
                    s.append(d);
                    i++;
                }
                out.add(new Token(Kind.STRING, s.toString(), startLine, startCol));
            } else {
                int start = i;
                while (i < n && !separator(text.charAt(i))) {
                    i++;
                }
                out.add(new Token(Kind.WORD, text.substring(start, i), line,
                        start - lineStart + 1));
            }
        }
        out.add(new Token(Kind.END, "end of file", line, i - lineStart + 1));
        return new InventorTokens(file, out);
    }

    private static boolean separator(char c) {
        return c <= ' ' || c == ',' || c == '#' || c == '"' || c == '{' || c == '}' || c == '['
                || c == ']';
    }

    Path file() {
        return file;
    }

    Token peek() {
        return tokens.get(pos);
    }

    Token peek(int ahead) {
        return tokens.get(Math.min(pos + ahead, tokens.size() - 1));
    }

    Token next() {
        Token t = tokens.get(pos);
        if (t.kind() != Kind.END) {
            pos++;
        }
        return t;
    }

    boolean at(Kind kind) {
        return peek().kind() == kind;
    }

    SourceLocation where(Token t) {
        return new SourceLocation(file, t.line(), t.column());
    }

    InputFileException error(Token t, String message) {
        return new InputFileException(where(t), message);
    }

    /** Describes a token for a message: the word, or the kind. */
    static String describe(Token t) {
        return switch (t.kind()) {
            case WORD -> "'" + t.text() + "'";
            case STRING -> "a string";
            case END -> "end of file";
            default -> "'" + t.text() + "'";
        };
    }
}
