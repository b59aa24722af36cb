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

  <artifactId>starl-platform-fakes</artifactId>
  <name>StarL platform fakes</name>
  <description>Robots that are not there: a fake iRobot Create speaking the Open Interface over a stream or a
    pseudo-terminal, and a fake AR.Drone 2.0 speaking AT commands and navdata over UDP, each moving the platform's
    own model. The drivers' tests run against them, and starl fake plays them to rehearse a deployment. Never
    shipped to a robot or a phone.</description>

  <dependencies>
    <dependency>
      <groupId>org.starl</groupId>
      <artifactId>starl-runtime</artifactId>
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
  </dependencies>
</project>
