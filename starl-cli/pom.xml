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

  <artifactId>starl-cli</artifactId>
  <name>StarL command line</name>
  <description>The starl command: compile, sim, check, plot, replay, run, android, bench.</description>

  <dependencies>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-runtime</artifactId>
    </dependency>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-sim</artifactId>
      <version>${project.version}</version>
    </dependency>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-platform-irobot-create</artifactId>
      <version>${project.version}</version>
    </dependency>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-platform-ardrone2</artifactId>
      <version>${project.version}</version>
    </dependency>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-lang</artifactId>
      <version>${project.version}</version>
    </dependency>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-bench</artifactId>
      <version>${project.version}</version>
    </dependency>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-platform-android</artifactId>
      <version>${project.version}</version>
    </dependency>
    <!-- starl fake: the fake Create and the fake AR.Drone, to rehearse a deployment without hardware. -->
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-platform-fakes</artifactId>
      <version>${project.version}</version>
    </dependency>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-sweep</artifactId>
      <version>${project.version}</version>
    </dependency>
    <!-- The progress bar of starl sweep: runs done, failures so far, an ETA. -->
    <dependency>
      <groupId>me.tongfei</groupId>
      <artifactId>progressbar</artifactId>
      <version>0.10.2</version>
    </dependency>
    <!-- D8, which turns class files into dex for starl android (PLATFORMS.md). -->
    <dependency>
      <groupId>com.android.tools</groupId>
      <artifactId>r8</artifactId>
      <version>8.5.35</version>
    </dependency>
    <!-- The debug key's self-signed certificate and the APK's JAR signature (PKCS#7) for starl android. -->
    <dependency>
      <groupId>org.bouncycastle</groupId>
      <artifactId>bcpkix-jdk18on</artifactId>
      <version>1.87</version>
    </dependency>
    <dependency>
      <groupId>org.bouncycastle</groupId>
      <artifactId>bcprov-jdk18on</artifactId>
      <version>1.87</version>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
    </dependency>
    <!-- Checks in a test that every class starl android ships exists at Android API level 26. -->
    <dependency>
      <groupId>org.codehaus.mojo</groupId>
      <artifactId>animal-sniffer</artifactId>
      <version>${animal-sniffer.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.awaitility</groupId>
      <artifactId>awaitility</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit-junit5</artifactId>
      <scope>test</scope>
    </dependency>
    <!-- ReservedPorts: the loopback ports the end-to-end runs hand their robots. -->
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-runtime</artifactId>
      <version>${project.version}</version>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.awaitility</groupId>
      <artifactId>awaitility</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>com.networknt</groupId>
      <artifactId>json-schema-validator</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <!-- bin/starl runs target/starl.jar. -->
    <finalName>starl</finalName>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
        <filtering>true</filtering>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <executions>
          <execution>
            <phase>package</phase>
            <goals>
              <goal>shade</goal>
            </goals>
            <configuration>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>org.starl.cli.StarlCommand</mainClass>
                </transformer>
              </transformers>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>META-INF/MANIFEST.MF</exclude>
                    <exclude>module-info.class</exclude>
                    <exclude>META-INF/versions/*/module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
