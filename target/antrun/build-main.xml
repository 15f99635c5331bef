<?xml version="1.0" encoding="UTF-8"?>
<project name="maven-antrun-" default="main">
  <target name="main">
    <available file="/work/wt/mesh/src/main/c/Makefile" property="native.present" />
    <exec if:set="native.present" xmlns:if="ant:if" failonerror="true" dir="/work/wt/mesh/src/main/c" executable="make">
      <arg value="JNI_INCLUDE=/work/wt/mesh/target/native/include" />
      <arg value="OUT=/work/wt/mesh/target/classes/native/linux-x86_64" />
      <arg value="OBJ=/work/wt/mesh/target/native/obj" />
    </exec>
  </target>
</project>
