<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>org.raja</groupId>
  <artifactId>raja</artifactId>
  <version>0.5.0-SNAPSHOT</version>
  <packaging>jar</packaging>

  <name>Raja</name>
  <description>A Java ray-tracing library and renderer, faithful to the 2001 Raja ray tracer.</description>

  <url>https://github.com/raja-raytracer/raja</url>
  <inceptionYear>2001</inceptionYear>

  <licenses>
    <license>
      <name>Apache License, Version 2.0</name>
      <url>https://www.apache.org/licenses/LICENSE-2.0.txt</url>
      <distribution>repo</distribution>
    </license>
  </licenses>

  <developers>
    <developer>
      <id>raja</id>
      <name>The Raja developers</name>
      <url>https://github.com/raja-raytracer/raja</url>
    </developer>
  </developers>

  <scm>
    <connection>scm:git:https://github.com/raja-raytracer/raja.git</connection>
    <developerConnection>scm:git:git@github.com:raja-raytracer/raja.git</developerConnection>
    <url>https://github.com/raja-raytracer/raja</url>
    <tag>HEAD</tag>
  </scm>

  <issueManagement>
    <system>GitHub Issues</system>
    <url>https://github.com/raja-raytracer/raja/issues</url>
  </issueManagement>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <junit.version>5.14.2</junit.version>
    <picocli.version>4.7.7</picocli.version>
    <!-- Where the shared scenes and reference images live (see README). -->
    <raja.shared>${project.basedir}/../shared</raja.shared>
  </properties>

  <dependencies>
    <!-- The only runtime dependency of the library. -->
    <dependency>
      <groupId>org.apache.commons</groupId>
      <artifactId>commons-math3</artifactId>
      <version>3.6.1</version>
    </dependency>

    <!-- Command line only (org.raja.cli): optional, so that embedding projects pull
         commons-math3 alone. The executable jar (classifier "cli") shades them in. -->
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
      <version>${picocli.version}</version>
      <optional>true</optional>
    </dependency>
    <!-- The chart of the trade-off study (org.raja.tradeoff, run by "raja tradeoff"): error
         against time with the Pareto front. Only the study needs it, so optional like picocli. -->
    <dependency>
      <groupId>org.knowm.xchart</groupId>
      <artifactId>xchart</artifactId>
      <version>3.8.8</version>
      <optional>true</optional>
    </dependency>
    <!-- The progress bar of the command line: a well-kept library rather than our own
         terminal code (it handles widths, ETA and redraws). Optional, like picocli. -->
    <dependency>
      <groupId>me.tongfei</groupId>
      <artifactId>progressbar</artifactId>
      <version>0.10.2</version>
      <optional>true</optional>
    </dependency>

    <!-- raja preview (org.raja.cli.preview) adds no dependency: its web server is the JDK's own
         com.sun.net.httpserver (module jdk.httpserver, in every JDK since 6, supported API), which
         does all the preview needs (one loopback socket, a few GET and POST routes, Server-Sent
         Events over a chunked response) and keeps the executable jar and its start-up as they
         are; Jetty or Javalin would bring some megabytes and their logging for a server that
         answers one browser on 127.0.0.1. docs/preview.md tells the rest. -->

    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>${junit.version}</version>
      <scope>test</scope>
    </dependency>
    <!-- Micro-benchmarks of the kernels (src/jmh/java, run by scripts/jmh.sh): test scope,
         because src/jmh/java is compiled with the test sources (see build-helper below). -->
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-core</artifactId>
      <version>1.37</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-generator-annprocess</artifactId>
      <version>1.37</version>
      <scope>test</scope>
    </dependency>
    <!-- The package layering, stated as a test (org.raja.ArchitectureTest): no cycles
         between packages, the families in their order, the core free of cli and io. -->
    <dependency>
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit-junit5</artifactId>
      <version>1.5.0</version>
      <scope>test</scope>
    </dependency>
    <!-- The browser test of raja preview (PreviewBrowserTest, tagged "browser"): drives
         Debian's chromium through its chromium-driver (installed by .ci/run), found at
         /usr/bin/chromedriver, so Selenium Manager never downloads a driver. -->
    <dependency>
      <groupId>org.seleniumhq.selenium</groupId>
      <artifactId>selenium-chrome-driver</artifactId>
      <version>4.53.0</version>
      <scope>test</scope>
    </dependency>
    <!-- Property-based fuzzing of the scene reader and the renderer (docs/reliability.md). -->
    <dependency>
      <groupId>net.jqwik</groupId>
      <artifactId>jqwik</artifactId>
      <version>1.9.3</version>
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
          <!-- -parameters: IDEs and reflection show the parameters' names, not arg0. -->
          <parameters>true</parameters>
          <compilerArgs>
            <arg>-Xlint:all</arg>
          </compilerArgs>
        </configuration>
      </plugin>
      <!-- The benchmarks (src/jmh/java: the JMH KernelBenchmark, the hand-run
           TorusSolverBenchmark) are not unit tests, so they live apart from src/test/java; they
           are compiled with the test sources on every build, so that they cannot rot, and may
           use the test helpers of their package. scripts/jmh.sh runs them. -->
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>build-helper-maven-plugin</artifactId>
        <version>3.6.0</version>
        <executions>
          <execution>
            <id>add-jmh-source</id>
            <phase>generate-test-sources</phase>
            <goals>
              <goal>add-test-source</goal>
            </goals>
            <configuration>
              <sources>
                <source>src/jmh/java</source>
              </sources>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.2</version>
        <configuration>
          <systemPropertyVariables>
            <raja.shared>${raja.shared}</raja.shared>
          </systemPropertyVariables>
          <argLine>-Xss16m</argLine>
          <!-- A hung test fails the build after 20 minutes instead of holding CI to its limit
               (the whole suite takes about 3). -->
          <forkedProcessTimeoutInSeconds>1200</forkedProcessTimeoutInSeconds>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
        <configuration>
          <archive>
            <manifestEntries>
              <Implementation-Version>${project.version}</Implementation-Version>
              <!-- The JPMS name of the library jar (an automatic module: every package is
                   open to readers; docs/embedding.md lists the packages meant for use). -->
              <Automatic-Module-Name>org.raja</Automatic-Module-Name>
            </manifestEntries>
          </archive>
        </configuration>
        <executions>
          <!-- The library jar holds the library alone: the command line (org.raja.cli) and the
               trade-off study behind it (org.raja.tradeoff) go to the executable "cli" jar
               below. One module, filtered, rather than modules: the packages are already
               layered and ArchitectureTest keeps the core free of them, so the split is a
               packaging matter (docs/embedding.md, "Artifacts"). -->
          <execution>
            <id>default-jar</id>
            <configuration>
              <excludes>
                <exclude>org/raja/cli/**</exclude>
                <exclude>org/raja/tradeoff/**</exclude>
              </excludes>
            </configuration>
          </execution>
          <!-- The test kit (classifier "testkit"): org.raja.form.BasicFormContract, the contract
               check a project defining its own form runs from its tests with one test-scoped
               dependency (examples/custom-form does). -DskipTests still compiles the tests, so
               install -DskipTests ships it. -->
          <execution>
            <id>testkit</id>
            <goals>
              <goal>test-jar</goal>
            </goals>
            <configuration>
              <classifier>testkit</classifier>
              <includes>
                <include>org/raja/form/BasicFormContract.class</include>
                <include>org/raja/form/BasicFormContract$*.class</include>
              </includes>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- The sources and Javadoc jars that Maven Central asks for and IDEs show. The Javadoc
           is checked with doclint (all groups but "missing", which the ArchitectureTest's
           documentation rule covers for the public types): an error fails the build. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-source-plugin</artifactId>
        <version>3.4.0</version>
        <configuration>
          <excludes>
            <exclude>org/raja/cli/**</exclude>
            <exclude>org/raja/tradeoff/**</exclude>
          </excludes>
        </configuration>
        <executions>
          <execution>
            <id>attach-sources</id>
            <goals>
              <goal>jar-no-fork</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-javadoc-plugin</artifactId>
        <version>3.12.0</version>
        <configuration>
          <doclint>all,-missing</doclint>
          <excludePackageNames>org.raja.cli:org.raja.cli.*:org.raja.tradeoff:org.raja.tradeoff.*</excludePackageNames>
          <failOnWarnings>false</failOnWarnings>
          <failOnError>true</failOnError>
          <quiet>true</quiet>
          <tags>
            <tag>
              <name>implSpec</name>
              <placement>a</placement>
              <head>Implementation Requirements:</head>
            </tag>
            <tag>
              <name>implNote</name>
              <placement>a</placement>
              <head>Implementation Note:</head>
            </tag>
            <tag>
              <name>apiNote</name>
              <placement>a</placement>
              <head>API Note:</head>
            </tag>
          </tags>
        </configuration>
        <executions>
          <execution>
            <id>attach-javadocs</id>
            <goals>
              <goal>jar</goal>
            </goals>
          </execution>
        </executions>
      </plugin>
      <!-- The second artifact: an executable jar with the command line's dependencies. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <version>3.6.0</version>
        <executions>
          <execution>
            <phase>package</phase>
            <goals>
              <goal>shade</goal>
            </goals>
            <configuration>
              <shadedArtifactAttached>true</shadedArtifactAttached>
              <shadedClassifierName>cli</shadedClassifierName>
              <createDependencyReducedPom>false</createDependencyReducedPom>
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
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>org.raja.cli.Main</mainClass>
                  <manifestEntries>
                    <Implementation-Version>${project.version}</Implementation-Version>
                    <Multi-Release>true</Multi-Release>
                  </manifestEntries>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
              </transformers>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <!-- The executable jar (shaded from the library jar, then completed below with the
           command line's classes). Its picocli is compiled from picocli's own released sources (the
           sources jar of the same version, same licence) for Java 17, in place of its Java 5
           class files: the JDK's AOT cache and AppCDS skip class files older than version 50
           ("Old class has been linked"), so every process loaded, verified and linked picocli
           from the jar. Measured with the launcher's caches (docs/performance.md, "Fixed cost
           of a process"): printing the version 0.26 -> 0.20 s, grid N=10 0.52 -> 0.46 s. Only the
           "cli" jar changes: the library jar holds no picocli, and its pom still names
           picocli (optional) as it was. -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <version>3.8.1</version>
        <executions>
          <execution>
            <id>picocli-sources</id>
            <phase>prepare-package</phase>
            <goals>
              <goal>unpack</goal>
            </goals>
            <configuration>
              <artifactItems>
                <artifactItem>
                  <groupId>info.picocli</groupId>
                  <artifactId>picocli</artifactId>
                  <version>${picocli.version}</version>
                  <classifier>sources</classifier>
                  <includes>picocli/**/*.java</includes>
                  <outputDirectory>${project.build.directory}/picocli-sources</outputDirectory>
                </artifactItem>
              </artifactItems>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-antrun-plugin</artifactId>
        <version>3.1.0</version>
        <executions>
          <execution>
            <!-- after the shade plugin (same phase, declared after it) -->
            <id>picocli-for-java-17</id>
            <phase>package</phase>
            <goals>
              <goal>run</goal>
            </goals>
            <configuration>
              <target>
                <property name="cli.jar" value="${project.build.directory}/${project.build.finalName}-cli.jar"/>
                <property name="cli.work" value="${project.build.directory}/cli-picocli17"/>
                <delete dir="${cli.work}"/>
                <mkdir dir="${cli.work}/classes"/>
                <javac srcdir="${project.build.directory}/picocli-sources" destdir="${cli.work}/classes" release="17"
                       encoding="UTF-8" debug="true" nowarn="true" includeantruntime="false"/>
                <unzip src="${cli.jar}" dest="${cli.work}/jar"/>
                <copy todir="${cli.work}/jar" overwrite="true">
                  <fileset dir="${cli.work}/classes"/>
                </copy>
                <!-- the command line and the study, which the library jar leaves out -->
                <copy todir="${cli.work}/jar" overwrite="true">
                  <fileset dir="${project.build.outputDirectory}" includes="org/raja/cli/**,org/raja/tradeoff/**"/>
                </copy>
                <delete file="${cli.jar}"/>
                <jar destfile="${cli.jar}" basedir="${cli.work}/jar" manifest="${cli.work}/jar/META-INF/MANIFEST.MF"/>
                <delete dir="${cli.work}"/>
              </target>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
