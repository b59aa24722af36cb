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

  <artifactId>starl-platform-irobot-create</artifactId>
  <name>StarL platform: iRobot Create</name>
  <description>The iRobot Create: plant model, way-point tracker and the Open Interface driver.</description>

  <dependencies>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-runtime</artifactId>
    </dependency>
    <!-- The runtime's test kit: FlagRecorder judges D1–A1 on a closed loop. -->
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
      <!-- The platform runs on Android 8 phones too: any API that API level 26 lacks fails the build. -->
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
