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

  <artifactId>starl-bench</artifactId>
  <name>StarL benchmarks</name>
  <description>The plain benchmark harness behind `starl bench`: performance figures live here, not in timed tests.</description>

  <dependencies>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-runtime</artifactId>
    </dependency>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-lang</artifactId>
      <version>${project.version}</version>
    </dependency>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-sim</artifactId>
      <version>${project.version}</version>
    </dependency>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-sweep</artifactId>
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
    <!-- Only to measure the drone model's integrator against Commons Math's (DroneIntegratorBenchmark). -->
    <dependency>
      <groupId>org.apache.commons</groupId>
      <artifactId>commons-math3</artifactId>
    </dependency>
    <!-- Only to measure the hand-written geometry against JOML's (GeometryBenchmark). -->
    <dependency>
      <groupId>org.joml</groupId>
      <artifactId>joml</artifactId>
    </dependency>
  </dependencies>

  <build>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
      </resource>
      <!-- The simulator benchmark's workload is the patrol app itself. -->
      <resource>
        <directory>${project.basedir}/../apps/patrol</directory>
        <targetPath>apps</targetPath>
        <includes>
          <include>patrol.starl</include>
        </includes>
      </resource>
      <!-- The wall-tour benchmark runs the paper's first experiment's app. -->
      <resource>
        <directory>${project.basedir}/../apps/reach-avoid-tour</directory>
        <targetPath>apps</targetPath>
        <includes>
          <include>tour.starl</include>
        </includes>
      </resource>
      <!-- The swap benchmark runs the antipodal swap. -->
      <resource>
        <directory>${project.basedir}/../apps/antipodal-swap</directory>
        <targetPath>apps</targetPath>
        <includes>
          <include>swap.starl</include>
        </includes>
      </resource>
      <!-- The race benchmark runs the paper's way-point race. -->
      <resource>
        <directory>${project.basedir}/../apps/waypoint-race</directory>
        <targetPath>apps</targetPath>
        <includes>
          <include>waypoint-race.starl</include>
        </includes>
      </resource>
      <!-- The falsification benchmark's planted weaknesses: the no-fly tour, and the falsifier's examples. -->
      <resource>
        <directory>${project.basedir}/../apps/no-fly-tour</directory>
        <targetPath>apps</targetPath>
        <includes>
          <include>no-fly.starl</include>
        </includes>
      </resource>
      <resource>
        <directory>${project.basedir}/../examples/falsify</directory>
        <targetPath>falsify</targetPath>
        <includes>
          <include>no-fly-wind*.json</include>
          <include>race-deadline*.json</include>
        </includes>
      </resource>
    </resources>
  </build>
</project>
