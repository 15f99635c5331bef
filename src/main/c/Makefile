# Builds libgraspsim_native.so: serial, TCP and SocketCAN byte/frame transport for org.graspsim.hw.
# Called by maven-antrun (phase process-classes) with JNI_INCLUDE, OUT and OBJ set.
JNI_INCLUDE ?= ../../../target/native/include
OUT ?= ../../../target/classes/native/linux-x86_64
OBJ ?= ../../../target/native/obj

# JAVA_HOME: the environment variable if set, else two levels above the real javac binary.
ifeq ($(strip $(JAVA_HOME)),)
JAVA_HOME := $(patsubst %/bin/javac,%,$(shell readlink -f "$$(command -v javac)"))
endif
ifeq ($(wildcard $(JAVA_HOME)/include/jni.h),)
$(error jni.h not found under JAVA_HOME=$(JAVA_HOME); set JAVA_HOME to a JDK)
endif

ifeq ($(origin CC),default)
CC := gcc
endif
CFLAGS := -std=c11 -O2 -fPIC -Wall -Wextra -Werror -Wshadow -Wformat=2 -Wvla \
          -I$(JAVA_HOME)/include -I$(JAVA_HOME)/include/linux -I$(JNI_INCLUDE)
LDFLAGS := -shared -pthread

SRC := $(wildcard *.c)
OBJS := $(patsubst %.c,$(OBJ)/%.o,$(SRC))
LIB := $(OUT)/libgraspsim_native.so

all: $(LIB)

$(LIB): $(OBJS)
	@mkdir -p $(OUT)
	$(CC) $(LDFLAGS) -o $@ $(OBJS)

$(OBJ)/%.o: %.c gs_native.h $(wildcard $(JNI_INCLUDE)/org_graspsim_hw_NativeBridge.h)
	@mkdir -p $(OBJ)
	$(CC) $(CFLAGS) -c -o $@ $<

clean:
	rm -f $(OBJS) $(LIB)

.PHONY: all clean
