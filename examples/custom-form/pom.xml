<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <!-- An application of its own that adds a form to Raja: see docs/extending.md.
       Build the library into the local repository first, from the repository root:
           mvn -B install -DskipTests
           mvn -B verify -f examples/custom-form/pom.xml -->
  <groupId>org.raja.examples</groupId>
  <artifactId>custom-form</artifactId>
  <version>0.5.0-SNAPSHOT</version>
  <packaging>jar</packaging>

  <name>Raja example: a custom form (the paraboloid)</name>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <junit.version>5.14.2</junit.version>
  </properties>

  <dependencies>
    <!-- The library alone (commons-math3 comes with it; the command line's picocli does not). -->
    <dependency>
      <groupId>org.raja</groupId>
      <artifactId>raja</artifactId>
      <version>0.5.0-SNAPSHOT</version>
    </dependency>
    <!-- The library's test kit: org.raja.form.BasicFormContract, the contract check of a form. -->
    <dependency>
      <groupId>org.raja</groupId>
      <artifactId>raja</artifactId>
      <version>0.5.0-SNAPSHOT</version>
      <classifier>testkit</classifier>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>${junit.version}</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
        <configuration>
          <release>17</release>
          <compilerArgs>
            <arg>-Xlint:all</arg>
          </compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.2</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
      </plugin>
    </plugins>
  </build>
</project>
