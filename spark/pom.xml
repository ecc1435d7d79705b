<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <!-- The Spark job of docs/distributed.md: a project of its own, built against the library by
       its coordinates (install the library first: mvn -B -q install -DskipTests), so that the
       library itself stays free of Spark. -->
  <groupId>org.raja</groupId>
  <artifactId>raja-spark</artifactId>
  <version>0.5.0-SNAPSHOT</version>
  <packaging>jar</packaging>

  <name>Raja on Apache Spark</name>
  <description>Renders Raja scenes (tiles of one image, frames of a camera path) as a Spark job.</description>

  <licenses>
    <license>
      <name>Apache License, Version 2.0</name>
      <url>https://www.apache.org/licenses/LICENSE-2.0.txt</url>
    </license>
  </licenses>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <raja.version>0.5.0-SNAPSHOT</raja.version>
    <!-- Spark 3.5 with Scala 2.12: the line that runs on Java 17 and that the clusters in use
         today (YARN, Kubernetes, standalone) mostly run; 3.5.10 is the newest of the line. -->
    <spark.version>3.5.10</spark.version>
    <scala.binary.version>2.12</scala.binary.version>
    <junit.version>5.14.2</junit.version>
    <!-- Spark 3.5 on Java 17 needs these (the list of Spark's launcher, JavaModuleOptions): the
         tests' JVM is a driver and, in local[N], its own executor. spark-submit adds them to the
         driver and executors itself. -->
    <spark.java17.opens>-XX:+IgnoreUnrecognizedVMOptions --add-opens=java.base/java.lang=ALL-UNNAMED --add-opens=java.base/java.lang.invoke=ALL-UNNAMED --add-opens=java.base/java.lang.reflect=ALL-UNNAMED --add-opens=java.base/java.io=ALL-UNNAMED --add-opens=java.base/java.net=ALL-UNNAMED --add-opens=java.base/java.nio=ALL-UNNAMED --add-opens=java.base/java.util=ALL-UNNAMED --add-opens=java.base/java.util.concurrent=ALL-UNNAMED --add-opens=java.base/java.util.concurrent.atomic=ALL-UNNAMED --add-opens=java.base/jdk.internal.ref=ALL-UNNAMED --add-opens=java.base/sun.nio.ch=ALL-UNNAMED --add-opens=java.base/sun.nio.cs=ALL-UNNAMED --add-opens=java.base/sun.security.action=ALL-UNNAMED --add-opens=java.base/sun.util.calendar=ALL-UNNAMED -Djdk.reflect.useDirectMethodHandle=false</spark.java17.opens>
  </properties>

  <!-- Spark 3.5 logs through log4j 2 behind slf4j 2 (log4j-slf4j2-impl); avro, which it also
       depends on, would put slf4j-api 1.7 first on the class path, and slf4j 1.7 finds no
       binding there: every log line of the driver and executors would be lost. -->
  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>org.slf4j</groupId>
        <artifactId>slf4j-api</artifactId>
        <version>2.0.7</version>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <!-- The renderer, by its coordinates: the job renders with the library, not a copy of it. -->
    <dependency>
      <groupId>org.raja</groupId>
      <artifactId>raja</artifactId>
      <version>${raja.version}</version>
    </dependency>
    <!-- The job's options, parsed as raja render parses them (the library's command line uses
         picocli too, and it is already a dependency of the project). -->
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
      <version>4.7.7</version>
    </dependency>
    <!-- Spark itself, and Hadoop's FileSystem API with it (hadoop-client-api): provided, since
         a cluster runs the job with its own Spark (spark-submit puts it on the class path); the
         tests run the real engine from it, in local and local-cluster modes. -->
    <dependency>
      <groupId>org.apache.spark</groupId>
      <artifactId>spark-core_${scala.binary.version}</artifactId>
      <version>${spark.version}</version>
      <scope>provided</scope>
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
            <arg>-Xlint:all,-processing,-classfile</arg>
          </compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.2</version>
        <configuration>
          <argLine>-Xss16m ${spark.java17.opens}</argLine>
          <systemPropertyVariables>
            <!-- raja render itself, to compare its PNG with the job's (installed with the library) -->
            <raja.cli.jar>${settings.localRepository}/org/raja/raja/${raja.version}/raja-${raja.version}-cli.jar</raja.cli.jar>
            <raja.scenes>${project.basedir}/../scenes</raja.scenes>
          </systemPropertyVariables>
          <environmentVariables>
            <!-- local-cluster mode: the workers (threads of the test JVM) launch executor JVMs
                 from SPARK_HOME/jars, here an empty directory made by the test; the class path
                 of the executors is spark.executor.extraClassPath (RealEngineTest). -->
            <SPARK_HOME>${project.build.directory}/spark-home</SPARK_HOME>
            <SPARK_SCALA_VERSION>${scala.binary.version}</SPARK_SCALA_VERSION>
          </environmentVariables>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
      </plugin>
      <!-- The jar to ship with spark-submit (classifier "job"): the job, the library and their
           dependencies (commons-math3, picocli), without Spark and Hadoop, which the cluster has. -->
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
              <shadedClassifierName>job</shadedClassifierName>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>module-info.class</exclude>
                    <exclude>META-INF/versions/*/module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>org.raja.spark.SparkRender</mainClass>
                  <manifestEntries>
                    <!-- the library's version: what the tiles' fingerprint names -->
                    <Implementation-Version>${raja.version}</Implementation-Version>
                  </manifestEntries>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
              </transformers>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
