package org.starl.platforms.android.app;

import android.content.Context;
import android.content.pm.PackageManager;
import android.os.Bundle;
import android.util.Log;
import java.io.File;
import java.io.FileInputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;

/** What the activity and the service share: the program, the files, the log, the running session. */
final class PhoneApp {
    private static final String TAG = "starl";
    private static RobotSession session;

    private PhoneApp() {
    }

    /** The program's class, from the manifest's meta-data. */
    static String program(Context context) {
        try {
            Bundle data = context.getPackageManager().getApplicationInfo(context.getPackageName(),
                    PackageManager.GET_META_DATA).metaData;
            String program = data == null ? null : data.getString(AppComponents.PROGRAM_META_DATA);
            if (program == null) {
                throw new IllegalStateException("the manifest names no program (" + AppComponents.PROGRAM_META_DATA + ")");
            }
            return program;
        } catch (PackageManager.NameNotFoundException e) {
            throw new IllegalStateException("this app's own package is not installed", e);
        }
    }

    /** The config the service runs: written by the activity when the user starts the robot. */
    static File configFile(Context context) {
        return new File(context.getFilesDir(), AppComponents.CONFIG_FILE);
    }

    /**
     * The app's folder on shared storage ({@code Android/data/PACKAGE/files}), where
     * {@code adb push} can put a config and {@code adb pull} fetch the traces; the private
     * files folder if there is no shared storage.
     */
    static File sharedFolder(Context context) {
        File folder = context.getExternalFilesDir(null);
        return folder != null ? folder : context.getFilesDir();
    }

    /** The traces of the runs, in {@link #sharedFolder}: what the session writes and {@link TraceProvider} shares. */
    static TraceFiles traceFiles(Context context) {
        return new TraceFiles(sharedFolder(context));
    }

    /** The one session of this process, shared by the service that runs it and the activity that shows it. */
    static synchronized RobotSession session(Context context) {
        if (session == null) {
            session = new RobotSession(address -> {
                org.starl.platforms.android.SppLink link = org.starl.platforms.android.SppLink.connect(address);
                return new RobotSession.CreateLink() {
                    @Override
                    public InputStream in() throws IOException {
                        return link.in();
                    }

                    @Override
                    public OutputStream out() throws IOException {
                        return link.out();
                    }

                    @Override
                    public void close() throws IOException {
                        link.close();
                    }
                };
            }, sharedFolder(context.getApplicationContext()), PhoneApp::log);
        }
        return session;
    }

    static void log(String line) {
        Log.i(TAG, line);
    }

    static String read(File file) throws IOException {
        try (InputStream in = new FileInputStream(file)) {
            return read(in);
        }
    }

    static String read(InputStream in) throws IOException {
        java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
        byte[] buffer = new byte[8192];
        for (int n = in.read(buffer); n >= 0; n = in.read(buffer)) {
            bytes.write(buffer, 0, n);
            if (bytes.size() > 1 << 20) {
                throw new IOException("larger than 1 MiB: not a robot config");
            }
        }
        return new String(bytes.toByteArray(), StandardCharsets.UTF_8);
    }

    static void write(File file, String text) throws IOException {
        try (OutputStream out = new FileOutputStream(file)) {
            out.write(text.getBytes(StandardCharsets.UTF_8));
        }
    }
}
