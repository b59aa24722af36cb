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

  <artifactId>starl-lang</artifactId>
  <name>StarL compiler</name>
  <description>The StarL compiler: .starl source to Java source to a runnable jar that depends on starl-runtime alone.</description>

  <properties>
    <starl.golden.update>false</starl.golden.update>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-runtime</artifactId>
    </dependency>
    <dependency>
      <groupId>org.antlr</groupId>
      <artifactId>antlr4-runtime</artifactId>
    </dependency>
    <dependency>
      <!-- LevenshteinDistance, for the "did you mean" of a misspelt name. -->
      <groupId>org.apache.commons</groupId>
      <artifactId>commons-text</artifactId>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <groupId>org.antlr</groupId>
        <artifactId>antlr4-maven-plugin</artifactId>
        <executions>
          <execution>
            <goals>
              <goal>antlr4</goal>
            </goals>
          </execution>
        </executions>
        <configuration>
          <visitor>false</visitor>
          <listener>false</listener>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <compilerArgs combine.children="append">
            <!-- The compiler runs once per JVM: a string concatenation compiled to invokedynamic
                 links on its first run, 3-7 ms in a fresh JVM for the first of each shape, and the
                 front end has dozens. Built with StringBuilder they cost nothing to link
                 (docs/reference/cli.md, "Start-up"). -->
            <arg>-XDstringConcat=inline</arg>
          </compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <!-- -Dstarl.golden.update=true rewrites the expected Java of the golden files (see GoldenTest). -->
          <systemPropertyVariables>
            <starl.golden.update>${starl.golden.update}</starl.golden.update>
            <starl.golden.dir>${project.basedir}/src/test/resources/golden</starl.golden.dir>
          </systemPropertyVariables>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
