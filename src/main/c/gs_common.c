/* Handle table, exception helpers and small utilities of libgraspsim_native. */
#include "gs_native.h"

#include <errno.h>
#include <poll.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#define GS_MAX_HANDLES 256

static struct gs_slot table[GS_MAX_HANDLES];
static pthread_mutex_t table_lock = PTHREAD_MUTEX_INITIALIZER;

static void throw_new(JNIEnv *env, const char *cls, const char *message) {
    jclass c = (*env)->FindClass(env, cls);
    if (c != NULL) {
        (*env)->ThrowNew(env, c, message);
    }
}

void gs_throw_io(JNIEnv *env, const char *message) {
    throw_new(env, "java/io/IOException", message);
}

void gs_throw_illegal(JNIEnv *env, const char *message) {
    throw_new(env, "java/lang/IllegalArgumentException", message);
}

void gs_throw_peer_closed(JNIEnv *env, const char *what) {
    char msg[1024];
    snprintf(msg, sizeof msg, "%s: peer closed", what);
    throw_new(env, "org/graspsim/hw/PeerClosedException", msg);
}

void gs_throw_errno(JNIEnv *env, int err, const char *what) {
    char text[128];
    if (strerror_r(err, text, sizeof text) != 0) {
        snprintf(text, sizeof text, "unknown error");
    }
    char msg[1024];
    snprintf(msg, sizeof msg, "%s: %s (errno %d)", what, text, err);
    jclass c = (*env)->FindClass(env, "org/graspsim/hw/NativeIOException");
    if (c == NULL) {
        return;
    }
    jmethodID ctor = (*env)->GetMethodID(env, c, "<init>", "(Ljava/lang/String;I)V");
    if (ctor == NULL) {
        return;
    }
    jstring jmsg = (*env)->NewStringUTF(env, msg);
    if (jmsg == NULL) {
        return;
    }
    jobject ex = (*env)->NewObject(env, c, ctor, jmsg, (jint)err);
    if (ex != NULL) {
        (*env)->Throw(env, (jthrowable)ex);
    }
}

int gs_check_range(JNIEnv *env, jbyteArray array, jint off, jint len) {
    if (array == NULL) {
        gs_throw_illegal(env, "buffer is null");
        return 0;
    }
    jsize size = (*env)->GetArrayLength(env, array);
    if (off < 0 || len < 0 || off > size || len > size - off) {
        char msg[512];
        snprintf(msg, sizeof msg, "range off=%d len=%d does not fit a buffer of %d bytes",
                 (int)off, (int)len, (int)size);
        gs_throw_illegal(env, msg);
        return 0;
    }
    return 1;
}

int gs_copy_string(JNIEnv *env, jstring s, char *buf, size_t size, const char *what) {
    if (s == NULL) {
        char msg[512];
        snprintf(msg, sizeof msg, "%s is null", what);
        gs_throw_illegal(env, msg);
        return 0;
    }
    jsize n = (*env)->GetStringUTFLength(env, s);
    if (n < 0 || (size_t)n >= size) {
        char msg[512];
        snprintf(msg, sizeof msg, "%s is longer than %zu bytes", what, size - 1);
        gs_throw_illegal(env, msg);
        return 0;
    }
    (*env)->GetStringUTFRegion(env, s, 0, (*env)->GetStringLength(env, s), buf);
    if ((*env)->ExceptionCheck(env)) {
        return 0;
    }
    buf[n] = '\0';
    if (memchr(buf, '\0', (size_t)n) != NULL) {
        char msg[512];
        snprintf(msg, sizeof msg, "%s contains a NUL character", what);
        gs_throw_illegal(env, msg);
        return 0;
    }
    return 1;
}

long long gs_now_ms(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (long long)ts.tv_sec * 1000LL + ts.tv_nsec / 1000000L;
}

struct gs_slot *gs_begin_io(JNIEnv *env, jlong handle, enum gs_kind expected, jbyteArray buf,
                            jint off, jint len, jint timeoutMs) {
    if (!gs_check_range(env, buf, off, len)) {
        return NULL;
    }
    if (timeoutMs < 0) {
        gs_throw_illegal(env, "timeout must be >= 0 ms");
        return NULL;
    }
    return gs_handle_acquire(env, handle, expected);
}

int gs_wait_fd(JNIEnv *env, struct gs_slot *s, short events, long long deadline, const char *op) {
    for (;;) {
        if (atomic_load(&s->closing)) {
            char msg[512];
            snprintf(msg, sizeof msg, "%s %s: handle closed during the call", op, s->name);
            gs_throw_io(env, msg);
            return -1;
        }
        long long left = deadline - gs_now_ms();
        if (left < 0) {
            left = 0;
        }
        int slice = left > GS_POLL_SLICE_MS ? GS_POLL_SLICE_MS : (int)left;
        struct pollfd p = {.fd = s->fd, .events = events, .revents = 0};
        int n = poll(&p, 1, slice);
        if (n < 0) {
            int err = errno;
            if (err == EINTR) {
                continue;
            }
            char msg[512];
            snprintf(msg, sizeof msg, "%s %s: poll", op, s->name);
            gs_throw_errno(env, err, msg);
            return -1;
        }
        if (n > 0) {
            return p.revents;
        }
        if (left <= slice) {
            return 0;
        }
    }
}

jlong gs_handle_new(JNIEnv *env, int fd, enum gs_kind kind, const char *name) {
    pthread_mutex_lock(&table_lock);
    for (int i = 0; i < GS_MAX_HANDLES; i++) {
        struct gs_slot *s = &table[i];
        if (s->kind == GS_FREE) {
            s->fd = fd;
            s->kind = kind;
            s->generation = (s->generation + 1) & 0x7FFFFFFFu;
            if (s->generation == 0) {
                s->generation = 1;
            }
            s->users = 0;
            atomic_store(&s->closing, 0);
            snprintf(s->name, sizeof s->name, "%s", name);
            jlong handle = ((jlong)s->generation << 16) | (jlong)(i + 1);
            pthread_mutex_unlock(&table_lock);
            return handle;
        }
    }
    pthread_mutex_unlock(&table_lock);
    close(fd);
    char msg[512];
    snprintf(msg, sizeof msg, "%s: too many open native handles (at most %d)", name,
             GS_MAX_HANDLES);
    gs_throw_io(env, msg);
    return 0;
}

/* Caller holds the lock. Returns the slot or NULL. */
static struct gs_slot *lookup(jlong handle) {
    if (handle <= 0) {
        return NULL;
    }
    long long idx = (handle & 0xFFFF) - 1;
    unsigned long long gen = (unsigned long long)handle >> 16;
    if (idx < 0 || idx >= GS_MAX_HANDLES) {
        return NULL;
    }
    struct gs_slot *s = &table[idx];
    if (s->kind == GS_FREE || s->generation != gen || atomic_load(&s->closing)) {
        return NULL;
    }
    return s;
}

struct gs_slot *gs_handle_acquire(JNIEnv *env, jlong handle, enum gs_kind expected) {
    pthread_mutex_lock(&table_lock);
    struct gs_slot *s = lookup(handle);
    if (s != NULL && expected != GS_FREE && s->kind != expected) {
        pthread_mutex_unlock(&table_lock);
        gs_throw_illegal(env, "native handle has the wrong kind for this call");
        return NULL;
    }
    if (s != NULL) {
        s->users++;
    }
    pthread_mutex_unlock(&table_lock);
    if (s == NULL) {
        gs_throw_io(env, "native handle is closed or invalid");
    }
    return s;
}

/* Caller holds the lock. */
static void finish_close(struct gs_slot *s) {
    close(s->fd);
    s->fd = -1;
    s->kind = GS_FREE;
    s->users = 0;
    s->name[0] = '\0';
}

void gs_handle_release(struct gs_slot *slot) {
    pthread_mutex_lock(&table_lock);
    slot->users--;
    if (slot->users == 0 && atomic_load(&slot->closing)) {
        finish_close(slot);
    }
    pthread_mutex_unlock(&table_lock);
}

void gs_handle_close(JNIEnv *env, jlong handle) {
    pthread_mutex_lock(&table_lock);
    struct gs_slot *s = lookup(handle);
    if (s == NULL) {
        pthread_mutex_unlock(&table_lock);
        gs_throw_io(env, "close: native handle is closed or invalid");
        return;
    }
    atomic_store(&s->closing, 1);
    if (s->users == 0) {
        finish_close(s);
    }
    pthread_mutex_unlock(&table_lock);
}
