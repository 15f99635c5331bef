package org.graspsim.core;

import javax.xml.stream.XMLInputFactory;

/**
 * The one way graspsim's StAX readers (logs, state files, scenario files) are made: DTDs and
 * external entities refused, so that no input file can make the program read another file or
 * expand entities without bound.
 */
public final class SafeXml {
    private SafeXml() {}

    /**
     * A new StAX input factory with DTDs and external entities switched off.
     *
     * @return the factory (not shared: factories are not thread-safe to configure)
     */
    public static XMLInputFactory inputFactory() {
        XMLInputFactory f = XMLInputFactory.newFactory();
        f.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        f.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        // problems come back as located exceptions; nothing is printed on stderr
        f.setXMLReporter((message, type, info, location) -> { });
        return f;
    }
}
