<?xml version="1.0" encoding="UTF-8"?>
<testsuite xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="https://maven.apache.org/surefire/maven-surefire-plugin/xsd/surefire-test-report.xsd" version="3.0.2" name="org.graspsim.mesh.ObjReaderTest" time="0.023" tests="8" errors="0" skipped="0" failures="0">
  <properties>
    <property name="java.specification.version" value="17"/>
    <property name="sun.jnu.encoding" value="UTF-8"/>
    <property name="java.class.path" value="/work/wt/mesh/target/test-classes:/work/wt/mesh/target/classes:/root/.m2/repository/com/github/stephengold/jbullet/1.0.3/jbullet-1.0.3.jar:/root/.m2/repository/com/github/stephengold/stack-alloc/1.0.2/stack-alloc-1.0.2.jar:/root/.m2/repository/javax/vecmath/vecmath/1.5.2/vecmath-1.5.2.jar:/root/.m2/repository/info/picocli/picocli/4.7.7/picocli-4.7.7.jar:/root/.m2/repository/org/junit/jupiter/junit-jupiter/5.11.4/junit-jupiter-5.11.4.jar:/root/.m2/repository/org/junit/jupiter/junit-jupiter-api/5.11.4/junit-jupiter-api-5.11.4.jar:/root/.m2/repository/org/opentest4j/opentest4j/1.3.0/opentest4j-1.3.0.jar:/root/.m2/repository/org/junit/platform/junit-platform-commons/1.11.4/junit-platform-commons-1.11.4.jar:/root/.m2/repository/org/junit/jupiter/junit-jupiter-params/5.11.4/junit-jupiter-params-5.11.4.jar:/root/.m2/repository/org/junit/jupiter/junit-jupiter-engine/5.11.4/junit-jupiter-engine-5.11.4.jar:/root/.m2/repository/org/junit/platform/junit-platform-engine/1.11.4/junit-platform-engine-1.11.4.jar:/root/.m2/repository/net/jqwik/jqwik/1.9.3/jqwik-1.9.3.jar:/root/.m2/repository/org/apiguardian/apiguardian-api/1.1.2/apiguardian-api-1.1.2.jar:/root/.m2/repository/net/jqwik/jqwik-api/1.9.3/jqwik-api-1.9.3.jar:/root/.m2/repository/net/jqwik/jqwik-web/1.9.3/jqwik-web-1.9.3.jar:/root/.m2/repository/net/jqwik/jqwik-time/1.9.3/jqwik-time-1.9.3.jar:/root/.m2/repository/net/jqwik/jqwik-engine/1.9.3/jqwik-engine-1.9.3.jar:"/>
    <property name="java.vm.vendor" value="Debian"/>
    <property name="sun.arch.data.model" value="64"/>
    <property name="java.vendor.url" value="https://tracker.debian.org/openjdk-17"/>
    <property name="os.name" value="Linux"/>
    <property name="java.vm.specification.version" value="17"/>
    <property name="sun.java.launcher" value="SUN_STANDARD"/>
    <property name="sun.boot.library.path" value="/usr/lib/jvm/java-17-openjdk-amd64/lib"/>
    <property name="sun.java.command" value="/work/wt/mesh/target/surefire/surefirebooter-20261213080908894_3.jar /work/wt/mesh/target/surefire 2026-12-13T08-09-08_822-jvmRun1 surefire-20261213080908894_1tmp surefire_0-20261213080908894_2tmp"/>
    <property name="jdk.debug" value="release"/>
    <property name="surefire.test.class.path" value="/work/wt/mesh/target/test-classes:/work/wt/mesh/target/classes:/root/.m2/repository/com/github/stephengold/jbullet/1.0.3/jbullet-1.0.3.jar:/root/.m2/repository/com/github/stephengold/stack-alloc/1.0.2/stack-alloc-1.0.2.jar:/root/.m2/repository/javax/vecmath/vecmath/1.5.2/vecmath-1.5.2.jar:/root/.m2/repository/info/picocli/picocli/4.7.7/picocli-4.7.7.jar:/root/.m2/repository/org/junit/jupiter/junit-jupiter/5.11.4/junit-jupiter-5.11.4.jar:/root/.m2/repository/org/junit/jupiter/junit-jupiter-api/5.11.4/junit-jupiter-api-5.11.4.jar:/root/.m2/repository/org/opentest4j/opentest4j/1.3.0/opentest4j-1.3.0.jar:/root/.m2/repository/org/junit/platform/junit-platform-commons/1.11.4/junit-platform-commons-1.11.4.jar:/root/.m2/repository/org/junit/jupiter/junit-jupiter-params/5.11.4/junit-jupiter-params-5.11.4.jar:/root/.m2/repository/org/junit/jupiter/junit-jupiter-engine/5.11.4/junit-jupiter-engine-5.11.4.jar:/root/.m2/repository/org/junit/platform/junit-platform-engine/1.11.4/junit-platform-engine-1.11.4.jar:/root/.m2/repository/net/jqwik/jqwik/1.9.3/jqwik-1.9.3.jar:/root/.m2/repository/org/apiguardian/apiguardian-api/1.1.2/apiguardian-api-1.1.2.jar:/root/.m2/repository/net/jqwik/jqwik-api/1.9.3/jqwik-api-1.9.3.jar:/root/.m2/repository/net/jqwik/jqwik-web/1.9.3/jqwik-web-1.9.3.jar:/root/.m2/repository/net/jqwik/jqwik-time/1.9.3/jqwik-time-1.9.3.jar:/root/.m2/repository/net/jqwik/jqwik-engine/1.9.3/jqwik-engine-1.9.3.jar:"/>
    <property name="sun.cpu.endian" value="little"/>
    <property name="user.home" value="/root"/>
    <property name="user.language" value="en"/>
    <property name="java.specification.vendor" value="Oracle Corporation"/>
    <property name="java.version.date" value="2025-04-15"/>
    <property name="java.home" value="/usr/lib/jvm/java-17-openjdk-amd64"/>
    <property name="basedir" value="/work/wt/mesh"/>
    <property name="file.separator" value="/"/>
    <property name="java.vm.compressedOopsMode" value="Zero based"/>
    <property name="line.separator" value="&#10;"/>
    <property name="java.vm.specification.vendor" value="Oracle Corporation"/>
    <property name="java.specification.name" value="Java Platform API Specification"/>
    <property name="surefire.real.class.path" value="/work/wt/mesh/target/surefire/surefirebooter-20261213080908894_3.jar"/>
    <property name="sun.management.compiler" value="HotSpot 64-Bit Tiered Compilers"/>
    <property name="java.runtime.version" value="17.0.15+6-Debian-1deb12u1"/>
    <property name="user.name" value="root"/>
    <property name="path.separator" value=":"/>
    <property name="os.version" value="6.18.44-fc-v1607"/>
    <property name="java.runtime.name" value="OpenJDK Runtime Environment"/>
    <property name="file.encoding" value="UTF-8"/>
    <property name="java.vm.name" value="OpenJDK 64-Bit Server VM"/>
    <property name="localRepository" value="/root/.m2/repository"/>
    <property name="java.vendor.url.bug" value="https://bugs.debian.org/openjdk-17"/>
    <property name="java.io.tmpdir" value="/tmp"/>
    <property name="java.version" value="17.0.15"/>
    <property name="user.dir" value="/work/wt/mesh"/>
    <property name="os.arch" value="amd64"/>
    <property name="java.vm.specification.name" value="Java Virtual Machine Specification"/>
    <property name="graspsim.root" value="/work/wt/mesh"/>
    <property name="native.encoding" value="UTF-8"/>
    <property name="java.library.path" value="/usr/java/packages/lib:/usr/lib/x86_64-linux-gnu/jni:/lib/x86_64-linux-gnu:/usr/lib/x86_64-linux-gnu:/usr/lib/jni:/lib:/usr/lib"/>
    <property name="java.vm.info" value="mixed mode, sharing"/>
    <property name="java.vendor" value="Debian"/>
    <property name="java.vm.version" value="17.0.15+6-Debian-1deb12u1"/>
    <property name="java.specification.maintenance.version" value="1"/>
    <property name="sun.io.unicode.encoding" value="UnicodeLittle"/>
    <property name="java.class.version" value="61.0"/>
  </properties>
  <testcase name="fanTriangulatesQuads" classname="org.graspsim.mesh.ObjReaderTest" time="0.012"/>
  <testcase name="reportsAnOutOfRangeIndexWithItsLine" classname="org.graspsim.mesh.ObjReaderTest" time="0.001"/>
  <testcase name="toleratesCrlfTrailingBlanksContinuationsCommentsLinesAndPoints" classname="org.graspsim.mesh.ObjReaderTest" time="0.001"/>
  <testcase name="neverOpensAMissingMaterialLibrary" classname="org.graspsim.mesh.ObjReaderTest" time="0.001"/>
  <testcase name="reportsABadNumberWithItsLine" classname="org.graspsim.mesh.ObjReaderTest" time="0.001"/>
  <testcase name="resolvesNegativeIndicesRelativeToTheLatestVertex" classname="org.graspsim.mesh.ObjReaderTest" time="0.001"/>
  <testcase name="reportsIndexZeroWithItsLine" classname="org.graspsim.mesh.ObjReaderTest" time="0.001"/>
  <testcase name="readsAllFourFaceFormsAndIgnoresGroupsAndMaterials" classname="org.graspsim.mesh.ObjReaderTest" time="0.001"/>
</testsuite>