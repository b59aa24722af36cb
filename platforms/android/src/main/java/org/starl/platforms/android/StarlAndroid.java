package org.starl.platforms.android;

import java.io.IOException;
import java.nio.file.Paths;
import java.util.concurrent.CountDownLatch;
import org.starl.runtime.program.ProgramFactory;
import org.starl.runtime.trace.TraceSink;

/**
 * The phone's entry point: {@code dalvikvm -cp APP-android.jar org.starl.platforms.android.StarlAndroid
 * ROBOT.json}, or {@link #start} from a phone app's service. Connects to the Create over
 * Bluetooth SPP, runs the program named in the config until the process is told to stop,
 * then stops the robot (wheels to 0, Create passive).
 */
public final class StarlAndroid {
    private StarlAndroid() {
    }

    /**
     * Connects to the Create named in {@code config} and starts the robot.
     *
     * @param log receives one line per event worth telling
     */
    public static PhoneRobot start(PhoneConfig config, TraceSink trace, LineLog log) throws IOException {
        ProgramFactory program;
        try {
            program = ProgramFactory.ofClass(Class.forName(config.program()));
        } catch (ClassNotFoundException e) {
            throw new IOException("program: no class " + config.program() + " in this build", e);
        }
        SppLink link = SppLink.connect(config.bluetooth());
        log.line("connected to the Create at " + config.bluetooth());
        return new PhoneRobot(config, program, link.in(), link.out(), trace, log::line);
    }

    /** Where the launcher's lines go (Android's log, a text view, standard error). */
    @FunctionalInterface
    public interface LineLog {
        /** One line. */
        void line(String text);
    }

    /** Runs the robot of the phone config {@code args[0]} (JSON) until the process is stopped. */
    public static void main(String[] args) throws IOException, InterruptedException {
        if (args.length != 1) {
            System.err.println("usage: StarlAndroid ROBOT.json");
            System.exit(64);
        }
        PhoneConfig config;
        try {
            config = PhoneConfig.load(Paths.get(args[0]));
        } catch (PhoneConfigException e) {
            System.err.println(e.getMessage());
            System.exit(65);
            return;
        }
        PhoneRobot robot = start(config, TraceSink.NONE, text -> System.err.println("starl: " + text));
        CountDownLatch forever = new CountDownLatch(1);
        Runtime.getRuntime().addShutdownHook(new Thread(robot::close, "starl-stop"));
        forever.await();
    }
}
