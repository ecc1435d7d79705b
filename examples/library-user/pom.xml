<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <!-- A separate project that uses Raja as a new user would, from its coordinates alone:
       builders and presets, a render job with progress and a cancel, a form of its own
       (an axis-aligned box) checked with the test kit. Build the library into the local
       repository first, from the repository root, then this project:
           mvn -B install -DskipTests
           mvn -B verify -f examples/library-user/pom.xml
       The test runs the program; to run it by hand, see LibraryUser's Javadoc. -->
  <groupId>org.raja.examples</groupId>
  <artifactId>library-user</artifactId>
  <version>0.5.0-SNAPSHOT</version>
  <packaging>jar</packaging>

  <name>Raja example: a library user (builders, presets, a render job, a form of its own)</name>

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
