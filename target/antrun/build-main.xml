<?xml version="1.0" encoding="UTF-8"?>
<project name="maven-antrun-" default="main">
  <target name="main">
    <available file="/work/main/src/main/c/Makefile" property="native.present" />
    <exec if:set="native.present" xmlns:if="ant:if" failonerror="true" dir="/work/main/src/main/c" executable="make">
      <arg value="JNI_INCLUDE=/work/main/target/native/include" />
      <arg value="OUT=/work/main/target/classes/native/linux-x86_64" />
      <arg value="OBJ=/work/main/target/native/obj" />
    </exec>
  </target>
</project>
