package org.raja;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.Architectures.layeredArchitecture;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.tngtech.archunit.core.domain.JavaClass;
import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.lang.ArchRule;
import com.tngtech.archunit.library.dependencies.SliceAssignment;
import com.tngtech.archunit.library.dependencies.SliceIdentifier;
import org.junit.jupiter.api.Test;

/**
 * The package layering of the library, as rules on its compiled classes. From the bottom: the
 * root values and {@code file} (how any file is written); then {@code math}, {@code texture},
 * {@code volume}, {@code shape}, {@code geometry}, {@code form}, {@code intersection},
 * {@code texturedform}, {@code solid}, {@code light}, {@code scene}; beside them {@code image}
 * (codecs) and {@code tile} above it; above the model {@code check}, {@code renderer} and
 * {@code io}; at the top {@code tradeoff} (its {@code report} room the only user of xchart),
 * {@code cli.preview} (the live preview's server, below the command line that starts it) and
 * {@code cli}. A package uses only packages below it, so there is no cycle; the core never uses
 * {@code cli} or {@code io}; the command line's libraries stay in the command line.
 */
class ArchitectureTest {
    private static final JavaClasses MAIN = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_JARS)
            .importPackages("org.raja");

    /** Each package of org.raja, the root included, is one slice. */
    private static final SliceAssignment BY_PACKAGE = new SliceAssignment() {
        @Override
        public SliceIdentifier getIdentifierOf(JavaClass c) {
            return SliceIdentifier.of(c.getPackageName());
        }

        @Override
        public String getDescription() {
            return "packages of org.raja";
        }
    };

    /** The model: every family, its values and the scene. */
    private static final String[] CORE_AND_SCENE = {"values", "math", "texture", "volume", "shape", "geometry",
        "form", "intersection", "texturedform", "solid", "light", "scene"};

    private static String[] append(String[] a, String... more) {
        String[] r = java.util.Arrays.copyOf(a, a.length + more.length);
        System.arraycopy(more, 0, r, a.length, more.length);
        return r;
    }

    private static ArchRule noCycles() {
        return slices().assignedFrom(BY_PACKAGE).should().beFreeOfCycles();
    }

    @Test
    void noCycleBetweenPackages() {
        noCycles().check(MAIN);
    }

    @Test
    void theCycleRuleCatchesACycle() {
        JavaClasses fixture = new ClassFileImporter().importPackages("org.raja.archfixture");
        AssertionError e = assertThrows(AssertionError.class, () -> noCycles().check(fixture));
        assertTrue(e.getMessage().contains("Cycle detected"), e.getMessage());
    }

    @Test
    void theFamiliesAreLayeredInTheirOrder() {
        layeredArchitecture().consideringOnlyDependenciesInLayers()
                .layer("values").definedBy("org.raja")
                .layer("file").definedBy("org.raja.file..")
                .layer("math").definedBy("org.raja.math..")
                .layer("texture").definedBy("org.raja.texture..")
                .layer("volume").definedBy("org.raja.volume..")
                .layer("shape").definedBy("org.raja.shape..")
                .layer("geometry").definedBy("org.raja.geometry..")
                .layer("form").definedBy("org.raja.form..")
                .layer("intersection").definedBy("org.raja.intersection..")
                .layer("texturedform").definedBy("org.raja.texturedform..")
                .layer("solid").definedBy("org.raja.solid..")
                .layer("light").definedBy("org.raja.light..")
                .layer("scene").definedBy("org.raja.scene..")
                .layer("image").definedBy("org.raja.image..")
                .layer("tile").definedBy("org.raja.tile..")
                .layer("check").definedBy("org.raja.check..")
                .layer("renderer").definedBy("org.raja.renderer..")
                .layer("io").definedBy("org.raja.io..")
                .layer("tradeoff").definedBy("org.raja.tradeoff")
                .layer("report").definedBy("org.raja.tradeoff.report..")
                .layer("preview").definedBy("org.raja.cli.preview..")
                .layer("cli").definedBy("org.raja.cli")
                .whereLayer("values").mayNotAccessAnyLayer()
                .whereLayer("file").mayNotAccessAnyLayer()
                .whereLayer("math").mayOnlyAccessLayers("values")
                .whereLayer("texture").mayOnlyAccessLayers("values")
                .whereLayer("volume").mayOnlyAccessLayers("values")
                .whereLayer("shape").mayOnlyAccessLayers("values")
                .whereLayer("geometry").mayOnlyAccessLayers("values", "texture", "volume")
                .whereLayer("form").mayOnlyAccessLayers("values", "math", "shape", "geometry")
                .whereLayer("intersection").mayOnlyAccessLayers("values", "texture", "volume", "shape",
                        "geometry", "form")
                .whereLayer("texturedform").mayOnlyAccessLayers("values", "texture", "shape", "geometry",
                        "form", "intersection")
                .whereLayer("solid").mayOnlyAccessLayers("values", "texture", "volume", "shape",
                        "geometry", "form", "intersection", "texturedform")
                .whereLayer("light").mayOnlyAccessLayers("values", "geometry")
                .whereLayer("scene").mayOnlyAccessLayers("values", "volume", "shape", "geometry", "solid",
                        "light")
                .whereLayer("image").mayOnlyAccessLayers("values", "file")
                .whereLayer("tile").mayOnlyAccessLayers("values", "file", "image")
                .whereLayer("check").mayOnlyAccessLayers(CORE_AND_SCENE)
                .whereLayer("renderer").mayOnlyAccessLayers(append(CORE_AND_SCENE, "file", "image"))
                .whereLayer("io").mayOnlyAccessLayers(append(CORE_AND_SCENE, "file"))
                .whereLayer("tradeoff").mayOnlyAccessLayers(append(CORE_AND_SCENE, "file", "image", "renderer", "io"))
                .whereLayer("report").mayOnlyAccessLayers("values", "file", "image", "renderer", "tradeoff")
                .whereLayer("preview").mayOnlyAccessLayers(append(CORE_AND_SCENE, "renderer"))
                .check(MAIN);
    }

    @Test
    void theCoreNeverUsesTheCommandLineNorTheSceneReader() {
        noClasses().that().resideOutsideOfPackages("org.raja.cli..", "org.raja.io..", "org.raja.tradeoff..")
                .should().dependOnClassesThat().resideInAnyPackage("org.raja.cli..", "org.raja.io..")
                .check(MAIN);
    }

    @Test
    void thePreviewsServerStaysInThePreview() {
        // the JDK's HTTP server, and the page, belong to raja preview alone; the preview itself
        // uses neither picocli nor the command line's classes (it is below org.raja.cli)
        noClasses().that().resideOutsideOfPackages("org.raja.cli.preview..")
                .should().dependOnClassesThat().resideInAnyPackage("com.sun.net.httpserver..")
                .check(MAIN);
        noClasses().that().resideInAPackage("org.raja.cli.preview..")
                .should().dependOnClassesThat().resideInAnyPackage("picocli..", "me.tongfei..", "org.raja.cli")
                .check(MAIN);
    }

    @Test
    void theCommandLineLibrariesStayInTheCommandLine() {
        noClasses().that().resideOutsideOfPackages("org.raja.cli..")
                .should().dependOnClassesThat().resideInAnyPackage("picocli..", "me.tongfei..")
                .check(MAIN);
        noClasses().that().resideOutsideOfPackages("org.raja.tradeoff.report..")
                .should().dependOnClassesThat().resideInAnyPackage("org.knowm..")
                .check(MAIN);
    }
}
