<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.starl</groupId>
    <artifactId>starl-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
    <relativePath>../../pom.xml</relativePath>
  </parent>

  <artifactId>starl-platform-android</artifactId>
  <name>StarL platform: Android phone</name>
  <description>An Android phone driving an iRobot Create over Bluetooth SPP: the serial link and a launcher.</description>

  <dependencies>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-runtime</artifactId>
    </dependency>
    <!-- The phone's config is JSON, read as strictly as a scenario, with a scenario's obstacles. -->
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-json</artifactId>
    </dependency>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-platform-irobot-create</artifactId>
      <version>${project.version}</version>
    </dependency>
    <!-- The Android API as stubs: compiled against, never shipped (the phone has the real classes). -->
    <dependency>
      <groupId>com.google.android</groupId>
      <artifactId>android</artifactId>
      <version>4.1.1.4</version>
      <scope>provided</scope>
    </dependency>
    <dependency>
      <groupId>org.awaitility</groupId>
      <artifactId>awaitility</artifactId>
      <scope>test</scope>
    </dependency>
    <!-- The tests drive a fake Create: test scope only, the phone never gets it. -->
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-platform-fakes</artifactId>
      <version>${project.version}</version>
      <scope>test</scope>
    </dependency>
    <!-- ReservedPorts: test ports no other test or JVM can take meanwhile. -->
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-runtime</artifactId>
      <version>${project.version}</version>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <!-- Runs on Android 8 phones: any API that API level 26 lacks fails the build. -->
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>animal-sniffer-maven-plugin</artifactId>
        <executions>
          <execution>
            <id>android-api-26</id>
            <phase>verify</phase>
            <goals>
              <goal>check</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
