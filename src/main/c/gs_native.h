/* Shared declarations of libgraspsim_native: the handle table and exception helpers.
 * The library only moves bytes (serial, TCP) and SocketCAN frames; every protocol lives in Java. */
#ifndef GS_NATIVE_H
#define GS_NATIVE_H

#define _DEFAULT_SOURCE 1

#include <jni.h>
#include <stdatomic.h>
#include <stddef.h>

/** ABI version; must equal NativeBridge.ABI_VERSION in Java. */
#define GS_ABI_VERSION 1

enum gs_kind { GS_FREE = 0, GS_SERIAL = 1, GS_TCP = 2, GS_SOCKETCAN = 3 };

/** A slot of the handle table. A handle is (generation << 16) | (slot index + 1). */
struct gs_slot {
    int fd;
    enum gs_kind kind;
    unsigned generation;
    int users;           /* calls currently using fd; guarded by the table lock */
    atomic_int closing;  /* set by close; polls notice it within one slice */
    char name[160];      /* device path, host:port or socketcan:iface, for messages */
};

/** Registers fd under a new handle; on a full table closes fd, throws and returns 0. */
jlong gs_handle_new(JNIEnv *env, int fd, enum gs_kind kind, const char *name);

/** Looks a handle up and marks it in use; throws and returns NULL when closed or invalid. */
struct gs_slot *gs_handle_acquire(JNIEnv *env, jlong handle, enum gs_kind expected);

/** Ends a use started by gs_handle_acquire; closes the fd if close was requested meanwhile. */
void gs_handle_release(struct gs_slot *slot);

/** Closes a handle; throws if it is not open. */
void gs_handle_close(JNIEnv *env, jlong handle);

/** Throws org.graspsim.hw.NativeIOException "WHAT: strerror (errno N)". err is a saved errno. */
void gs_throw_errno(JNIEnv *env, int err, const char *what);

/** Throws java.io.IOException with the message. */
void gs_throw_io(JNIEnv *env, const char *message);

/** Throws org.graspsim.hw.PeerClosedException "WHAT: peer closed". */
void gs_throw_peer_closed(JNIEnv *env, const char *what);

/** Throws java.lang.IllegalArgumentException with the message. */
void gs_throw_illegal(JNIEnv *env, const char *message);

/** Checks a (array, off, len) triple; throws and returns 0 when it does not fit. */
int gs_check_range(JNIEnv *env, jbyteArray array, jint off, jint len);

/** Copies a Java string into buf (modified UTF-8); throws and returns 0 on null or overflow. */
int gs_copy_string(JNIEnv *env, jstring s, char *buf, size_t size, const char *what);

/** Milliseconds of CLOCK_MONOTONIC. */
long long gs_now_ms(void);

/** Longest single poll(2) wait, so that a concurrent close is noticed promptly. */
#define GS_POLL_SLICE_MS 50

/** Starts a transfer: checks (buf, off, len) and timeoutMs >= 0, then acquires the handle as
 * gs_handle_acquire does; throws and returns NULL when any of that fails. */
struct gs_slot *gs_begin_io(JNIEnv *env, jlong handle, enum gs_kind expected, jbyteArray buf,
                            jint off, jint len, jint timeoutMs);

/** Polls the slot's fd for events until deadline (gs_now_ms() time), in slices of
 * GS_POLL_SLICE_MS, retrying on EINTR. Returns revents, 0 on timeout, or -1 with an exception
 * pending ("OP NAME: handle closed during the call", or the poll errno). */
int gs_wait_fd(JNIEnv *env, struct gs_slot *s, short events, long long deadline, const char *op);

#endif
