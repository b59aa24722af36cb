package org.starl.cli;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.tngtech.archunit.core.domain.JavaClass;
import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.lang.ArchRule;
import com.tngtech.archunit.library.dependencies.SliceAssignment;
import com.tngtech.archunit.library.dependencies.SliceIdentifier;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The dependency rule and the determinism rules of docs/architecture.md, checked over every
 * module's main classes (this module depends on all of them).
 */
class ArchitectureTest {
    private static final String RUNTIME = "org.starl.runtime..";
    private static final String JSON = "org.starl.json..";
    private static final String LANG = "org.starl.lang..";
    private static final String SIM = "org.starl.sim..";
    private static final String PLATFORMS = "org.starl.platforms..";
    private static final String FAKES = "org.starl.platforms.fakes..";
    private static final String CLI = "org.starl.cli..";
    private static final String BENCH = "org.starl.bench..";
    private static final String SWEEP = "org.starl.sweep..";
    /** Each module's packages under {@code org.starl.}: the cycle rules slice each of them by subpackage. */
    private static final List<String> MODULE_PACKAGES = List.of("runtime", "json", "lang", "sim", "sweep", "bench", "cli",
            "platforms.irobotcreate", "platforms.ardrone2", "platforms.android", "platforms.fakes");
    /** The one class allowed to read the wall clock and let a thread sleep. */
    private static final String REAL_CLOCK = "org.starl.runtime.time.WallClock";

    private static JavaClasses classes;

    @BeforeAll
    static void importClasses() {
        classes = new ClassFileImporter()
                .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
                // The test-jars on the classpath (the runtime's test support, the fake Create's pty) are tests too.
                .withImportOption(location -> !location.contains("-tests.jar"))
                .importPackages("org.starl");
    }

    private static void check(ArchRule rule) {
        rule.check(classes);
    }

    /** A rule about a module that may not exist yet; theRulesSeeEveryModule says which do. */
    private static void checkModuleRule(ArchRule rule) {
        rule.allowEmptyShould(true).check(classes);
    }

    private static ArchRule unseededRandomness() {
        return noClasses().should().dependOnClassesThat().haveFullyQualifiedName("java.util.Random")
                .orShould().callMethod(Math.class, "random")
                .orShould().callMethod(StrictMath.class, "random")
                .because("every random draw comes from a seeded RandomSource handed in as a parameter");
    }

    private static ArchRule wallTimeOutsideTheRealClock() {
        return noClasses().that().doNotHaveFullyQualifiedName(REAL_CLOCK)
                .should().callMethod(System.class, "nanoTime")
                .orShould().callMethod(System.class, "currentTimeMillis")
                .orShould().callMethod(Thread.class, "sleep", long.class)
                .orShould().callMethod(Thread.class, "sleep", long.class, int.class)
                .because("time comes from a Clock, so that the simulator can substitute virtual time");
    }

    /**
     * No cycle among the packages of {@code org.starl.<module>}: the module's own package is a
     * slice too, beside each subpackage (with its subpackages), so that a cycle through the
     * classes at the top is seen.
     */
    private static ArchRule packageCyclesIn(String module) {
        return slices().assignedFrom(packagesOf("org.starl." + module)).should().beFreeOfCycles()
                .because("the packages of a module depend on one another one way, so that each can be read, "
                        + "tested and replaced from the bottom up");
    }

    /** {@code root} itself is one slice, and each of its subpackages with everything below it is one. */
    private static SliceAssignment packagesOf(String root) {
        return new SliceAssignment() {
            @Override
            public SliceIdentifier getIdentifierOf(JavaClass javaClass) {
                String name = javaClass.getPackageName();
                if (name.equals(root)) {
                    return SliceIdentifier.of(root);
                }
                if (!name.startsWith(root + ".")) {
                    return SliceIdentifier.ignore();
                }
                int end = name.indexOf('.', root.length() + 1);
                return SliceIdentifier.of(end < 0 ? name : name.substring(0, end));
            }

            @Override
            public String getDescription() {
                return "the packages of " + root + ": itself and each subpackage";
            }
        };
    }

    @Test
    void theRulesSeeEveryModule() {
        assertThat(classes.containPackage("org.starl.runtime.time")).isTrue();
        assertThat(classes.containPackage("org.starl.json")).isTrue();
        assertThat(classes.containPackage("org.starl.cli")).isTrue();
        assertThat(classes.containPackage("org.starl.platforms.irobotcreate")).isTrue();
        assertThat(classes.containPackage("org.starl.platforms.android")).isTrue();
        assertThat(classes.containPackage("org.starl.platforms.fakes.create")).isTrue();
    }

    @Test
    void robotPlatformsDependOnNoOtherPlatform() {
        check(noClasses().that().resideInAPackage("org.starl.platforms.irobotcreate..")
                .should().dependOnClassesThat().resideInAnyPackage("org.starl.platforms.ardrone2..",
                        "org.starl.platforms.android.."));
        check(noClasses().that().resideInAPackage("org.starl.platforms.ardrone2..")
                .should().dependOnClassesThat().resideInAnyPackage("org.starl.platforms.irobotcreate..",
                        "org.starl.platforms.android.."));
    }

    @Test
    void theAndroidModuleDependsOnlyOnTheRuntimeTheCreateTheJsonToolkitAndAndroid() {
        check(noClasses().that().resideInAPackage("org.starl.platforms.android..")
                .should().dependOnClassesThat().resideOutsideOfPackages(RUNTIME, "org.starl.platforms.irobotcreate..",
                        "org.starl.platforms.android..", JSON, "com.fasterxml.jackson..", "android..", "java.."));
    }

    @Test
    void theJsonToolkitDependsOnlyOnTheRuntimeAndJackson() {
        // The phone reads its config with it: nothing of the simulator, the compiler or the CLI may come along.
        check(noClasses().that().resideInAPackage(JSON)
                .should().dependOnClassesThat().resideOutsideOfPackages(JSON, RUNTIME, "com.fasterxml.jackson..",
                        "java.."));
    }

    /** Classes that break the determinism rules, to show the rules do catch them. */
    static final class Offender {
        double draw() {
            return Math.random() + new java.util.Random(1).nextDouble();
        }

        long now() throws InterruptedException {
            Thread.sleep(1);
            return System.nanoTime();
        }
    }

    @Test
    void theDeterminismRulesRejectAnOffender() {
        JavaClasses offender = new ClassFileImporter().importClasses(Offender.class);
        assertThatThrownBy(() -> unseededRandomness().check(offender))
                .hasMessageContaining("Math.random").hasMessageContaining("java.util.Random");
        assertThatThrownBy(() -> wallTimeOutsideTheRealClock().check(offender))
                .hasMessageContaining("nanoTime").hasMessageContaining("sleep");
    }

    @Test
    void theCycleRuleRejectsACycle() {
        JavaClasses cycle = new ClassFileImporter().importPackages("org.starl.cli.cyclefixture");
        assertThatThrownBy(() -> packageCyclesIn("cli.cyclefixture").check(cycle))
                .hasMessageContaining("Cycle detected").hasMessageContaining("first").hasMessageContaining("second");
    }

    @Test
    void theCycleRuleSeesACycleThroughTheModulesOwnPackage() {
        JavaClasses cycle = new ClassFileImporter().importPackages("org.starl.cli.topcyclefixture");
        assertThatThrownBy(() -> packageCyclesIn("cli.topcyclefixture").check(cycle))
                .hasMessageContaining("Cycle detected").hasMessageContaining("Top").hasMessageContaining("Below");
    }

    @Test
    void theModulesDependOnOneAnotherWithoutACycle() {
        check(slices().matching("org.starl.(*)..").should().beFreeOfCycles());
        check(slices().matching("org.starl.platforms.(*)..").should().beFreeOfCycles());
    }

    @Test
    void noModuleHasAPackageCycle() {
        // Every module is checked before the test fails, so that one failure names every cycle.
        List<String> cycles = new ArrayList<>();
        for (String module : MODULE_PACKAGES) {
            cycles.addAll(packageCyclesIn(module).allowEmptyShould(true).evaluate(classes)
                    .getFailureReport().getDetails());
        }
        assertThat(cycles).isEmpty();
    }

    @Test
    void amongTheSimulatorsPackagesOnlyTheAppLoaderUsesTheCompiler() {
        // The simulator runs compiled programs through the runtime's interfaces; compiling a
        // .starl scenario on the fly is the one job of org.starl.sim.apps (and of the CLI).
        check(noClasses().that().resideInAPackage(SIM).and().resideOutsideOfPackage("org.starl.sim.apps..")
                .should().dependOnClassesThat().resideInAPackage(LANG));
    }

    @Test
    void runtimeDependsOnNoOtherModule() {
        check(noClasses().that().resideInAPackage(RUNTIME)
                .should().dependOnClassesThat().resideInAnyPackage(JSON, LANG, SIM, PLATFORMS, CLI, BENCH, SWEEP));
    }

    @Test
    void compilerDependsOnlyOnTheRuntime() {
        checkModuleRule(noClasses().that().resideInAPackage(LANG)
                .should().dependOnClassesThat().resideInAnyPackage(JSON, SIM, PLATFORMS, CLI, BENCH, SWEEP));
    }

    @Test
    void simulatorDependsOnNoPlatformAndNotOnTheCli() {
        checkModuleRule(noClasses().that().resideInAPackage(SIM)
                .should().dependOnClassesThat().resideInAnyPackage(PLATFORMS, CLI, BENCH, SWEEP));
    }

    @Test
    void sweepsDependOnTheSimulatorAndOnNoPlatformByName() {
        checkModuleRule(noClasses().that().resideInAPackage(SWEEP)
                .should().dependOnClassesThat().resideInAnyPackage(PLATFORMS, CLI, BENCH));
    }

    @Test
    void onlyTheViewerUsesSwing() {
        // A headless run must not load Swing: only the viewer's package, loaded with --gui or
        // replay, and the CLI's classes that start it may touch it or the viewer.
        check(noClasses().that().resideOutsideOfPackage("org.starl.sim.view..")
                .should().dependOnClassesThat().resideInAPackage("javax.swing.."));
        check(noClasses().that().resideInAPackage(SIM).and().resideOutsideOfPackage("org.starl.sim.view..")
                .should().dependOnClassesThat().resideInAPackage("org.starl.sim.view.."));
        check(noClasses().that().resideInAPackage(CLI)
                .and().doNotHaveFullyQualifiedName("org.starl.cli.GuiRun")
                .and().doNotHaveFullyQualifiedName("org.starl.cli.ReplayCommand")
                .should().dependOnClassesThat().resideInAPackage("org.starl.sim.view.."));
    }

    @Test
    void theTraceModelKnowsNoneOfItsReaders() {
        // One reader of traces in sim.trace; the checker, the plots, the view and the export
        // read through it, so it must not lean on any of them.
        check(noClasses().that().resideInAPackage("org.starl.sim.trace..")
                .should().dependOnClassesThat().resideInAnyPackage("org.starl.sim.check..", "org.starl.sim.plot..",
                        "org.starl.sim.view..", "org.starl.sim.export.."));
    }

    @Test
    void platformsDependOnlyOnTheRuntime() {
        checkModuleRule(noClasses().that().resideInAPackage(PLATFORMS)
                .should().dependOnClassesThat().resideInAnyPackage(LANG, SIM, CLI, BENCH, SWEEP));
    }

    @Test
    void theCliDrivesRealRobotsThroughThePlatformSpiAlone() {
        // starl run finds the platform by the config's name; only the Android packager, which
        // bundles the Create's module into the phone's dex, names one. starl fake plays the
        // fakes, which build their bodies from the platforms' models themselves.
        check(noClasses().that().resideInAPackage(CLI)
                .and().doNotHaveFullyQualifiedName("org.starl.cli.AndroidCommand")
                .should().dependOnClassesThat(JavaClass.Predicates.resideInAPackage(PLATFORMS)
                        .and(JavaClass.Predicates.resideOutsideOfPackage(FAKES))));
        check(noClasses().that().resideInAPackage(CLI)
                .and().haveSimpleNameNotStartingWith("Fake")
                .should().dependOnClassesThat().resideInAPackage(FAKES));
    }

    @Test
    void noRobotAndNoPhoneDependsOnTheFakes() {
        // The fakes are test doubles and rehearsal props: starl android must never ship them.
        check(noClasses().that().resideInAnyPackage("org.starl.platforms.irobotcreate..",
                        "org.starl.platforms.ardrone2..", "org.starl.platforms.android..", RUNTIME)
                .should().dependOnClassesThat().resideInAPackage(FAKES));
    }

    @Test
    void benchmarksAreUsedOnlyByTheCli() {
        check(noClasses().that().resideOutsideOfPackages(BENCH, CLI)
                .should().dependOnClassesThat().resideInAPackage(BENCH));
    }

    @Test
    void noModuleUsesUnseededRandomness() {
        check(unseededRandomness());
    }

    @Test
    void onlyTheRealClockReadsTheWallClockOrSleeps() {
        check(wallTimeOutsideTheRealClock());
    }
}
