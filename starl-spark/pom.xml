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

  <artifactId>starl-spark</artifactId>
  <name>StarL sweeps on Spark</name>
  <description>A sweep's runs as the tasks of an Apache Spark job, its rows written as Parquet.</description>

  <properties>
    <!-- Spark 4 is built for Java 17 (its floor is 17.0.11) and runs in-process on ours; one
         version and one Scala suffix for every Spark artifact. -->
    <spark.version>4.3.0</spark.version>
    <scala.binary.version>2.13</scala.binary.version>
    <!-- Spark's own list (org.apache.spark.launcher.JavaModuleOptions of ${spark.version}):
         what spark-submit gives the driver and the executors, so the tests' in-process Spark
         gets it too. The flags a JDK 17 does not know are skipped by IgnoreUnrecognizedVMOptions. -->
    <spark.java.options>-XX:+IgnoreUnrecognizedVMOptions
      --add-modules=jdk.incubator.vector
      --add-opens=java.base/java.lang=ALL-UNNAMED
      --add-opens=java.base/java.lang.invoke=ALL-UNNAMED
      --add-opens=java.base/java.lang.reflect=ALL-UNNAMED
      --add-opens=java.base/java.io=ALL-UNNAMED
      --add-opens=java.base/java.net=ALL-UNNAMED
      --add-opens=java.base/java.nio=ALL-UNNAMED
      --add-opens=java.base/java.util=ALL-UNNAMED
      --add-opens=java.base/java.util.concurrent=ALL-UNNAMED
      --add-opens=java.base/java.util.concurrent.atomic=ALL-UNNAMED
      --add-opens=java.base/jdk.internal.ref=ALL-UNNAMED
      --add-opens=java.base/sun.nio.ch=ALL-UNNAMED
      --add-opens=java.base/sun.nio.cs=ALL-UNNAMED
      --add-opens=java.base/sun.security.action=ALL-UNNAMED
      --add-opens=java.base/sun.util.calendar=ALL-UNNAMED
      --add-opens=java.security.jgss/sun.security.krb5=ALL-UNNAMED
      -Dio.netty.tryReflectionSetAccessible=true
      -Dio.netty.allocator.type=pooled
      -Dio.netty.handler.ssl.defaultEndpointVerificationAlgorithm=NONE
      --sun-misc-unsafe-memory-access=allow
      --enable-native-access=ALL-UNNAMED</spark.java.options>
  </properties>

  <dependencyManagement>
    <dependencies>
      <!-- One Jackson for this module: the project's ${jackson.version}, every artifact of it.
           Spark ${spark.version} brings Jackson 2.21 with jackson-module-scala 2.21, which
           refuses any other databind minor at run time; and Maven alone would mix our databind
           2.23 with Spark's core 2.21. jackson-module-scala_2.13 is released in step with
           Jackson, so the BOM lifts it to 2.23 as well: StarL's scenario and trace reading keeps
           the Jackson it is built and tested with, and the in-process Spark of the tests runs on
           it (one minor newer than its own, which the tests exercise: JSON of the plans and
           Parquet). On a cluster the question does not arise: Spark uses its own Jackson and the
           shaded jar carries ours relocated (see the shade plugin below). -->
      <dependency>
        <groupId>com.fasterxml.jackson</groupId>
        <artifactId>jackson-bom</artifactId>
        <version>${jackson.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-sweep</artifactId>
      <version>${project.version}</version>
    </dependency>
    <!-- The cluster has Spark: compiled against, never shaded. -->
    <dependency>
      <groupId>org.apache.spark</groupId>
      <artifactId>spark-sql_${scala.binary.version}</artifactId>
      <version>${spark.version}</version>
      <scope>provided</scope>
    </dependency>
    <!-- Found by ServiceLoader: the executors simulate Creates and drones with them. -->
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-platform-irobot-create</artifactId>
      <version>${project.version}</version>
      <scope>runtime</scope>
    </dependency>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-platform-ardrone2</artifactId>
      <version>${project.version}</version>
      <scope>runtime</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <!-- The benchmark of Spark's overhead against the local sweep (docs/sweeps.md):
           mvn -q -pl starl-spark test-compile exec:exec, after the reactor's install. -->
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <version>3.6.4</version>
        <configuration>
          <executable>java</executable>
          <classpathScope>test</classpathScope>
          <commandlineArgs>${spark.java.options} -cp %classpath org.starl.spark.SparkSweepBenchmark</commandlineArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <argLine>${spark.java.options}</argLine>
          <environmentVariables>
            <!-- Spark would otherwise look up this host's outward address; the tests stay on loopback. -->
            <SPARK_LOCAL_IP>127.0.0.1</SPARK_LOCAL_IP>
          </environmentVariables>
        </configuration>
      </plugin>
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
              <!-- spark-submit is handed target/starl-spark.jar. -->
              <finalName>starl-spark</finalName>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <artifactSet>
                <excludes>
                  <!-- provided, so never included; listed so that no new dependency brings them in. -->
                  <exclude>org.apache.spark:*</exclude>
                  <exclude>org.scala-lang:*</exclude>
                  <exclude>org.scala-lang.modules:*</exclude>
                  <exclude>org.apache.hadoop:*</exclude>
                  <!-- The local sweep's results table (80 MB of native libraries): the job
                       writes Parquet through Spark, its executors never open a database. -->
                  <exclude>org.duckdb:*</exclude>
                </excludes>
              </artifactSet>
              <relocations>
                <!-- The cluster's Spark has a Jackson of its own on the class path before ours. -->
                <relocation>
                  <pattern>com.fasterxml.jackson</pattern>
                  <shadedPattern>org.starl.shaded.jackson</shadedPattern>
                </relocation>
                <!-- So does ANTLR (Spark's SQL parser); StarL's parser is generated for 4.13.2,
                     and a Spark of another ANTLR line could not read its tables. -->
                <relocation>
                  <pattern>org.antlr.v4.runtime</pattern>
                  <shadedPattern>org.starl.shaded.antlr</shadedPattern>
                </relocation>
              </relocations>
              <transformers>
                <!-- The platforms are found by ServiceLoader: every module's service files, merged. -->
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>org.starl.spark.SparkSweep</mainClass>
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
                <!-- jackson-core's Java 11+ variants of its number parser: the shade plugin
                     rewrites their contents but leaves them at com/fasterxml/... under
                     META-INF/versions (MSHADE-406), where they would be the cluster's Jackson's
                     classes in name. The base classes run on every Java. -->
                <filter>
                  <artifact>com.fasterxml.jackson.core:jackson-core</artifact>
                  <excludes>
                    <exclude>META-INF/versions/**</exclude>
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
