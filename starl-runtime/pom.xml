<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.starl</groupId>
    <artifactId>starl-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>

  <artifactId>starl-runtime</artifactId>
  <name>StarL runtime</name>
  <description>What every compiled StarL program links against, on a robot (desktop Java or Android 8) and in the simulator.</description>

  <!-- No library at run time: the phone gets these classes alone. Its geometry is written out
       (docs/architecture.md, Geometry: JOML gives other bits, which would change every trace). -->

  <build>
    <plugins>
      <!-- The test platforms (testplants) serve the simulator's and the platforms' tests too. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <executions>
          <execution>
            <goals>
              <goal>test-jar</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
      <!-- The index of the runtime's class files (META-INF/starl/runtime-classes.txt), by which the
           compiler finds them in a jar without listing every entry of it: src/build/RuntimeClassIndex.java,
           run with the java on the PATH, the one the build runs on. -->
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <version>3.6.4</version>
        <executions>
          <execution>
            <id>runtime-class-index</id>
            <phase>process-classes</phase>
            <goals>
              <goal>exec</goal>
            </goals>
            <configuration>
              <executable>java</executable>
              <arguments>
                <argument>${project.basedir}/src/build/RuntimeClassIndex.java</argument>
                <argument>${project.build.outputDirectory}</argument>
              </arguments>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- The runtime runs on Android 8 phones: any API that API level 26 lacks fails the build. -->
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
