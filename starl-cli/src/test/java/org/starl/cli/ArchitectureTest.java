package org.starl.cli;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.lang.ArchRule;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The dependency rule and the determinism rules of docs/architecture.md, checked over every
 * module's main classes (this module depends on all of them).
 */
class ArchitectureTest {
    private static final String RUNTIME = "org.starl.runtime..";
    private static final String LANG = "org.starl.lang..";
    private static final String SIM = "org.starl.sim..";
    private static final String PLATFORMS = "org.starl.platforms..";
    private static final String CLI = "org.starl.cli..";
    /** The one class allowed to read the wall clock and let a thread sleep. */
    private static final String REAL_CLOCK = "org.starl.runtime.time.WallClock";

    private static JavaClasses classes;

    @BeforeAll
    static void importClasses() {
        classes = new ClassFileImporter()
                .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
                .importPackages("org.starl");
    }

    private static void check(ArchRule rule) {
        rule.allowEmptyShould(true).check(classes);
    }

    @Test
    void runtimeDependsOnNoOtherModule() {
        check(noClasses().that().resideInAPackage(RUNTIME)
                .should().dependOnClassesThat().resideInAnyPackage(LANG, SIM, PLATFORMS, CLI));
    }

    @Test
    void compilerDependsOnlyOnTheRuntime() {
        check(noClasses().that().resideInAPackage(LANG)
                .should().dependOnClassesThat().resideInAnyPackage(SIM, PLATFORMS, CLI));
    }

    @Test
    void simulatorDependsOnNoPlatformAndNotOnTheCli() {
        check(noClasses().that().resideInAPackage(SIM)
                .should().dependOnClassesThat().resideInAnyPackage(PLATFORMS, CLI));
    }

    @Test
    void platformsDependOnlyOnTheRuntime() {
        check(noClasses().that().resideInAPackage(PLATFORMS)
                .should().dependOnClassesThat().resideInAnyPackage(LANG, SIM, CLI));
    }

    @Test
    void noModuleUsesUnseededRandomness() {
        check(noClasses().should().dependOnClassesThat().haveFullyQualifiedName("java.util.Random")
                .orShould().callMethod(Math.class, "random")
                .orShould().callMethod(StrictMath.class, "random")
                .because("every random draw comes from a seeded RandomSource handed in as a parameter"));
    }

    @Test
    void onlyTheRealClockReadsTheMonotonicClockOrSleeps() {
        check(noClasses().that().doNotHaveFullyQualifiedName(REAL_CLOCK)
                .should().callMethod(System.class, "nanoTime")
                .orShould().callMethod(System.class, "currentTimeMillis")
                .orShould().callMethod(Thread.class, "sleep", long.class)
                .orShould().callMethod(Thread.class, "sleep", long.class, int.class)
                .because("time comes from a Clock, so that the simulator can substitute virtual time"));
    }
}
