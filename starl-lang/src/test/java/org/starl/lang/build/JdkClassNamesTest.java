package org.starl.lang.build;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Locale;
import javax.tools.JavaFileManager.Location;
import javax.tools.JavaFileObject;
import javax.tools.StandardJavaFileManager;
import javax.tools.StandardLocation;
import javax.tools.ToolProvider;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class JdkClassNamesTest {
    private StandardJavaFileManager javac;

    @BeforeEach
    void openTheFileManager() {
        javac = ToolProvider.getSystemJavaCompiler().getStandardFileManager(null, Locale.ROOT, StandardCharsets.UTF_8);
    }

    @AfterEach
    void closeIt() throws IOException {
        javac.close();
    }

    @Test
    void everyClassFileOfTheJdksPackagesThatGeneratedCodeUsesGetsJavacsOwnName() throws IOException {
        List<String> checked = new ArrayList<>();
        for (String[] modulePackage : new String[][] {{"java.base", "java.lang"}, {"java.base", "java.util"},
                {"java.base", "java.util.function"}, {"java.base", "java.lang.invoke"}, {"java.compiler", "javax.tools"}}) {
            Location module = javac.getLocationForModule(StandardLocation.SYSTEM_MODULES, modulePackage[0]);
            for (JavaFileObject file : javac.list(module, modulePackage[1], EnumSet.allOf(JavaFileObject.Kind.class), true)) {
                String javacs = javac.inferBinaryName(module, file);
                if (file.getKind() == JavaFileObject.Kind.CLASS) {
                    assertThat(JdkClassNames.binaryName(javac, module, file)).as(file.getName()).isEqualTo(javacs);
                    checked.add(javacs);
                } else {
                    // Such as java/util/currency.data: javac's to name.
                    assertThat(JdkClassNames.binaryName(javac, module, file)).as(file.getName()).isNull();
                }
            }
        }
        assertThat(checked).contains("java.lang.Object", "java.util.Map$Entry", "java.util.function.BooleanSupplier",
                "java.lang.invoke.LambdaMetafactory", "javax.tools.JavaCompiler").hasSizeGreaterThan(1_000);
    }

    @Test
    void aFileOfAnotherModuleOrOutsideTheImageIsLeftToJavac(@TempDir Path dir) throws IOException {
        Location base = javac.getLocationForModule(StandardLocation.SYSTEM_MODULES, "java.base");
        Location compiler = javac.getLocationForModule(StandardLocation.SYSTEM_MODULES, "java.compiler");
        JavaFileObject object = javac.list(base, "java.lang", EnumSet.of(JavaFileObject.Kind.CLASS), false).iterator().next();
        assertThat(JdkClassNames.binaryName(javac, compiler, object)).isNull();
        assertThat(JdkClassNames.binaryName(javac, StandardLocation.CLASS_PATH, object)).isNull();

        Path onDisk = dir.resolve("modules/java.base/p/Q.class");
        Files.createDirectories(onDisk.getParent());
        Files.write(onDisk, new byte[] {1});
        JavaFileObject file = javac.getJavaFileObjects(onDisk).iterator().next();
        assertThat(JdkClassNames.binaryName(javac, base, file)).isNull();
    }
}
