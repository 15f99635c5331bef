/* Byte streams: serial lines (termios raw 8N1) and TCP connections, read/write with timeouts. */
#include "gs_native.h"
#include "org_graspsim_hw_NativeBridge.h"

#include <errno.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <termios.h>
#include <unistd.h>

#define GS_MAX_IO_CHUNK 4096

struct baud_entry {
    int rate;
    speed_t code;
};

static const struct baud_entry BAUDS[] = {
    {1200, B1200},     {2400, B2400},     {4800, B4800},     {9600, B9600},
    {19200, B19200},   {38400, B38400},   {57600, B57600},   {115200, B115200},
    {230400, B230400}, {460800, B460800}, {921600, B921600},
};

JNIEXPORT jint JNICALL Java_org_graspsim_hw_NativeBridge_abiVersion(JNIEnv *env, jclass cls) {
    (void)env;
    (void)cls;
    return GS_ABI_VERSION;
}

JNIEXPORT jlong JNICALL Java_org_graspsim_hw_NativeBridge_serialOpen(JNIEnv *env, jclass cls,
                                                                     jstring jpath, jint baud) {
    (void)cls;
    char path[128];
    if (!gs_copy_string(env, jpath, path, sizeof path, "serial device path")) {
        return 0;
    }
    speed_t code = 0;
    int found = 0;
    for (size_t i = 0; i < sizeof BAUDS / sizeof BAUDS[0]; i++) {
        if (BAUDS[i].rate == baud) {
            code = BAUDS[i].code;
            found = 1;
        }
    }
    char what[512];
    if (!found) {
        snprintf(what, sizeof what,
                 "open %s: unsupported baud rate %d; valid: 1200, 2400, 4800, 9600, 19200, "
                 "38400, 57600, 115200, 230400, 460800, 921600",
                 path, (int)baud);
        gs_throw_io(env, what);
        return 0;
    }
    int fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        int err = errno;
        snprintf(what, sizeof what, "open %s", path);
        gs_throw_errno(env, err, what);
        return 0;
    }
    struct termios tio;
    if (tcgetattr(fd, &tio) != 0) {
        int err = errno;
        close(fd);
        snprintf(what, sizeof what, "open %s: tcgetattr (not a serial device?)", path);
        gs_throw_errno(env, err, what);
        return 0;
    }
    cfmakeraw(&tio);
    tio.c_cflag &= ~(tcflag_t)(CSIZE | PARENB | CSTOPB | CRTSCTS);
    tio.c_cflag |= CS8 | CLOCAL | CREAD;
    tio.c_iflag &= ~(tcflag_t)(IXON | IXOFF | IXANY);
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    if (cfsetispeed(&tio, code) != 0 || cfsetospeed(&tio, code) != 0 ||
        tcsetattr(fd, TCSANOW, &tio) != 0) {
        int err = errno;
        close(fd);
        snprintf(what, sizeof what, "open %s: set %d baud 8N1 raw", path, (int)baud);
        gs_throw_errno(env, err, what);
        return 0;
    }
    tcflush(fd, TCIOFLUSH);
    return gs_handle_new(env, fd, GS_SERIAL, path);
}

JNIEXPORT jlong JNICALL Java_org_graspsim_hw_NativeBridge_tcpConnect(JNIEnv *env, jclass cls,
                                                                     jstring jhost, jint port,
                                                                     jint timeoutMs) {
    (void)cls;
    char host[128];
    if (!gs_copy_string(env, jhost, host, sizeof host, "host")) {
        return 0;
    }
    if (port < 1 || port > 65535 || timeoutMs < 0) {
        char msg[512];
        snprintf(msg, sizeof msg, "connect %s:%d: port must be in [1, 65535], timeout >= 0",
                 host, (int)port);
        gs_throw_illegal(env, msg);
        return 0;
    }
    char what[160];
    snprintf(what, sizeof what, "%s:%d", host, (int)port);
    char service[16];
    snprintf(service, sizeof service, "%d", (int)port);
    struct addrinfo hints;
    memset(&hints, 0, sizeof hints);
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    struct addrinfo *list = NULL;
    int rc = getaddrinfo(host, service, &hints, &list);
    if (rc != 0) {
        char msg[512];
        snprintf(msg, sizeof msg, "connect %s: cannot resolve host: %s", what, gai_strerror(rc));
        gs_throw_io(env, msg);
        return 0;
    }
    long long deadline = gs_now_ms() + timeoutMs;
    int last_err = ECONNREFUSED;
    int fd = -1;
    for (struct addrinfo *ai = list; ai != NULL && fd < 0; ai = ai->ai_next) {
        int s = socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC,
                       ai->ai_protocol);
        if (s < 0) {
            last_err = errno;
            continue;
        }
        if (connect(s, ai->ai_addr, ai->ai_addrlen) == 0) {
            fd = s;
            break;
        }
        int err = errno;
        if (err != EINPROGRESS) {
            last_err = err;
            close(s);
            continue;
        }
        struct pollfd p = {.fd = s, .events = POLLOUT, .revents = 0};
        long long left = deadline - gs_now_ms();
        int n = poll(&p, 1, left > 0 ? (int)left : 0);
        if (n < 0) {
            last_err = errno;
            close(s);
            continue;
        }
        if (n == 0) {
            last_err = ETIMEDOUT;
            close(s);
            continue;
        }
        int soerr = 0;
        socklen_t len = sizeof soerr;
        if (getsockopt(s, SOL_SOCKET, SO_ERROR, &soerr, &len) != 0) {
            soerr = errno;
        }
        if (soerr != 0) {
            last_err = soerr;
            close(s);
            continue;
        }
        fd = s;
    }
    freeaddrinfo(list);
    if (fd < 0) {
        char msg[512];
        snprintf(msg, sizeof msg, "connect %s", what);
        gs_throw_errno(env, last_err, msg);
        return 0;
    }
    int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    return gs_handle_new(env, fd, GS_TCP, what);
}

/* gs_wait_fd, and a descriptor that is not open (POLLNVAL) is an error: -1 with an exception
 * pending. */
static int wait_for(JNIEnv *env, struct gs_slot *s, short events, long long deadline,
                    const char *op) {
    int ev = gs_wait_fd(env, s, events, deadline, op);
    if (ev > 0 && (ev & POLLNVAL)) {
        char msg[512];
        snprintf(msg, sizeof msg, "%s %s: descriptor is not open", op, s->name);
        gs_throw_io(env, msg);
        return -1;
    }
    return ev;
}

/* Starts a byte transfer: checks the arguments and acquires a serial or TCP handle; throws and
 * returns NULL otherwise (a SocketCAN handle included). op names the call in messages. */
static struct gs_slot *begin_stream(JNIEnv *env, jlong handle, jbyteArray buf, jint off,
                                    jint len, jint timeoutMs, const char *op) {
    struct gs_slot *s = gs_begin_io(env, handle, GS_FREE, buf, off, len, timeoutMs);
    if (s != NULL && s->kind == GS_SOCKETCAN) {
        gs_handle_release(s);
        char msg[512];
        snprintf(msg, sizeof msg, "%s: a SocketCAN handle moves frames, not bytes", op);
        gs_throw_illegal(env, msg);
        return NULL;
    }
    return s;
}

static int is_hangup_errno(int err) {
    return err == EIO || err == ECONNRESET || err == EPIPE || err == ENXIO;
}

/* Throws for a failed transfer: PeerClosedException "OP NAME: peer closed" when the peer hung
 * up, else NativeIOException "OP NAME: strerror (errno N)". */
static void throw_transfer_failure(JNIEnv *env, const struct gs_slot *s, const char *op,
                                   int hangup, int err) {
    char what[512];
    snprintf(what, sizeof what, "%s %s", op, s->name);
    if (hangup) {
        gs_throw_peer_closed(env, what);
    } else {
        gs_throw_errno(env, err, what);
    }
}

JNIEXPORT jint JNICALL Java_org_graspsim_hw_NativeBridge_read(JNIEnv *env, jclass cls,
                                                              jlong handle, jbyteArray buf,
                                                              jint off, jint len,
                                                              jint timeoutMs) {
    (void)cls;
    struct gs_slot *s = begin_stream(env, handle, buf, off, len, timeoutMs, "read");
    if (s == NULL) {
        return -1;
    }
    if (len > GS_MAX_IO_CHUNK) {
        len = GS_MAX_IO_CHUNK;
    }
    jint result = 0;
    long long deadline = gs_now_ms() + timeoutMs;
    char chunk[GS_MAX_IO_CHUNK];
    while (len > 0) {
        int ev = wait_for(env, s, POLLIN, deadline, "read");
        if (ev < 0) {
            result = -1;
            break;
        }
        if (ev == 0) {
            break; /* timeout: 0 bytes */
        }
        ssize_t n = read(s->fd, chunk, (size_t)len);
        if (n > 0) {
            (*env)->SetByteArrayRegion(env, buf, off, (jsize)n, (const jbyte *)chunk);
            result = (jint)n;
            break;
        }
        int err = errno; /* n <= 0 from here on */
        int hangup = n == 0 || is_hangup_errno(err);
        if (!hangup && (err == EAGAIN || err == EWOULDBLOCK || err == EINTR)) {
            if (!(ev & (POLLHUP | POLLERR))) {
                continue;
            }
            hangup = 1; /* nothing to read and the peer is gone */
        }
        throw_transfer_failure(env, s, "read", hangup, err);
        result = -1;
        break;
    }
    gs_handle_release(s);
    return result;
}

JNIEXPORT jint JNICALL Java_org_graspsim_hw_NativeBridge_write(JNIEnv *env, jclass cls,
                                                               jlong handle, jbyteArray buf,
                                                               jint off, jint len,
                                                               jint timeoutMs) {
    (void)cls;
    struct gs_slot *s = begin_stream(env, handle, buf, off, len, timeoutMs, "write");
    if (s == NULL) {
        return -1;
    }
    long long deadline = gs_now_ms() + timeoutMs;
    jint done = 0;
    char chunk[GS_MAX_IO_CHUNK];
    while (done < len) {
        jint want = len - done > GS_MAX_IO_CHUNK ? GS_MAX_IO_CHUNK : len - done;
        (*env)->GetByteArrayRegion(env, buf, off + done, want, (jbyte *)chunk);
        int ev = wait_for(env, s, POLLOUT, deadline, "write");
        if (ev < 0) {
            done = -1;
            break;
        }
        if (ev == 0) {
            break; /* timeout: report what was written */
        }
        ssize_t n = s->kind == GS_TCP ? send(s->fd, chunk, (size_t)want, MSG_NOSIGNAL)
                                      : write(s->fd, chunk, (size_t)want);
        if (n > 0) {
            done += (jint)n;
            continue;
        }
        int err = errno;
        if (n < 0 && (err == EAGAIN || err == EWOULDBLOCK || err == EINTR)) {
            continue;
        }
        throw_transfer_failure(env, s, "write", n == 0 || is_hangup_errno(err), err);
        done = -1;
        break;
    }
    gs_handle_release(s);
    return done;
}

JNIEXPORT void JNICALL Java_org_graspsim_hw_NativeBridge_close(JNIEnv *env, jclass cls,
                                                               jlong handle) {
    (void)cls;
    gs_handle_close(env, handle);
}
