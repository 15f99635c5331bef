/* SocketCAN raw sockets: open an interface, send and receive classic CAN frames. */
#include "gs_native.h"
#include "org_graspsim_hw_NativeBridge.h"

#include <errno.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <stdio.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

JNIEXPORT jlong JNICALL Java_org_graspsim_hw_NativeBridge_canOpen(JNIEnv *env, jclass cls,
                                                                  jstring jiface) {
    (void)cls;
    char iface[IFNAMSIZ + 8];
    if (!gs_copy_string(env, jiface, iface, sizeof iface, "CAN interface name")) {
        return 0;
    }
    char what[64];
    snprintf(what, sizeof what, "socketcan:%s", iface);
    if (strlen(iface) == 0 || strlen(iface) >= IFNAMSIZ) {
        char msg[512];
        snprintf(msg, sizeof msg, "%s: interface name must have 1 to %d characters", what,
                 IFNAMSIZ - 1);
        gs_throw_illegal(env, msg);
        return 0;
    }
    int fd = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
    if (fd < 0) {
        int err = errno;
        gs_throw_errno(env, err, what);
        return 0;
    }
    struct ifreq ifr;
    memset(&ifr, 0, sizeof ifr);
    memcpy(ifr.ifr_name, iface, strlen(iface));
    if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
        int err = errno;
        close(fd);
        gs_throw_errno(env, err, what);
        return 0;
    }
    struct sockaddr_can addr;
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (bind(fd, (struct sockaddr *)&addr, sizeof addr) < 0) {
        int err = errno;
        close(fd);
        gs_throw_errno(env, err, what);
        return 0;
    }
    return gs_handle_new(env, fd, GS_SOCKETCAN, what);
}

JNIEXPORT jboolean JNICALL Java_org_graspsim_hw_NativeBridge_canSend(JNIEnv *env, jclass cls,
                                                                     jlong handle, jint id,
                                                                     jboolean extended,
                                                                     jbyteArray data, jint len,
                                                                     jint timeoutMs) {
    (void)cls;
    if (!gs_check_range(env, data, 0, len)) {
        return JNI_FALSE;
    }
    unsigned max_id = extended ? CAN_EFF_MASK : CAN_SFF_MASK;
    if (len > 8 || id < 0 || (unsigned)id > max_id || timeoutMs < 0) {
        gs_throw_illegal(env, "CAN frame: id out of range, more than 8 data bytes or timeout < 0");
        return JNI_FALSE;
    }
    struct gs_slot *s = gs_handle_acquire(env, handle, GS_SOCKETCAN);
    if (s == NULL) {
        return JNI_FALSE;
    }
    struct can_frame frame;
    memset(&frame, 0, sizeof frame);
    frame.can_id = (canid_t)id | (extended ? CAN_EFF_FLAG : 0);
    frame.can_dlc = (unsigned char)len;
    (*env)->GetByteArrayRegion(env, data, 0, len, (jbyte *)frame.data);
    jboolean sent = JNI_FALSE;
    for (;;) {
        int ev = gs_wait_fd(env, s, POLLOUT, gs_now_ms() + timeoutMs, "send");
        if (ev <= 0) {
            break;
        }
        ssize_t n = write(s->fd, &frame, sizeof frame);
        if (n == (ssize_t)sizeof frame) {
            sent = JNI_TRUE;
            break;
        }
        int err = n < 0 ? errno : EIO;
        if (err == EAGAIN || err == EINTR || err == ENOBUFS) {
            continue;
        }
        char what[512];
        snprintf(what, sizeof what, "send %s", s->name);
        gs_throw_errno(env, err, what);
        break;
    }
    gs_handle_release(s);
    return sent;
}

/* Receives one frame into out (>= 12 bytes: can_id little-endian incl. EFF/RTR/ERR flags,
 * then 8 data bytes). Returns the DLC, or -1 on timeout (or with an exception pending). */
JNIEXPORT jint JNICALL Java_org_graspsim_hw_NativeBridge_canReceive(JNIEnv *env, jclass cls,
                                                                    jlong handle,
                                                                    jbyteArray out,
                                                                    jint timeoutMs) {
    (void)cls;
    struct gs_slot *s = gs_begin_io(env, handle, GS_SOCKETCAN, out, 0, 12, timeoutMs);
    if (s == NULL) {
        return -1;
    }
    jint result = -1;
    for (;;) {
        int ev = gs_wait_fd(env, s, POLLIN, gs_now_ms() + timeoutMs, "receive");
        if (ev <= 0) {
            break;
        }
        struct can_frame frame;
        ssize_t n = read(s->fd, &frame, sizeof frame);
        if (n < 0) {
            int err = errno;
            if (err == EAGAIN || err == EINTR) {
                continue;
            }
            char what[512];
            snprintf(what, sizeof what, "receive %s", s->name);
            gs_throw_errno(env, err, what);
            break;
        }
        if (n != (ssize_t)sizeof frame || frame.can_dlc > 8) {
            continue; /* not a classic frame: skip it */
        }
        unsigned char packed[12];
        memset(packed, 0, sizeof packed);
        for (int i = 0; i < 4; i++) {
            packed[i] = (unsigned char)((frame.can_id >> (8 * i)) & 0xFF);
        }
        memcpy(packed + 4, frame.data, frame.can_dlc);
        (*env)->SetByteArrayRegion(env, out, 0, 12, (const jbyte *)packed);
        result = frame.can_dlc;
        break;
    }
    gs_handle_release(s);
    return result;
}
