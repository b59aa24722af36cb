package org.starl.platforms.android.app;

import android.app.Activity;
import android.bluetooth.BluetoothAdapter;
import android.bluetooth.BluetoothDevice;
import android.content.ActivityNotFoundException;
import android.content.ClipData;
import android.content.ContentResolver;
import android.content.Intent;
import android.content.pm.PackageManager;
import android.graphics.Typeface;
import android.net.Uri;
import android.os.Build;
import android.os.Bundle;
import android.os.Handler;
import android.os.Looper;
import android.os.Process;
import android.text.InputType;
import android.view.Gravity;
import android.view.View;
import android.widget.Button;
import android.widget.EditText;
import android.widget.LinearLayout;
import android.widget.ScrollView;
import android.widget.TextView;
import java.io.File;
import java.io.FileNotFoundException;
import java.io.IOException;
import java.io.InputStream;
import java.util.List;
import org.starl.platforms.android.PhoneConfig;

/**
 * The app's one screen, built in code (the APK has no resources): the robot config to load or
 * paste, Start and Stop, the robot's state, the trace to share with another app, and the
 * paired Bluetooth devices to take the Create's address from. Asks for the run-time
 * permissions ({@link RuntimePermissions}) before the robot starts.
 */
public final class StarlActivity extends Activity {
    private static final int OPEN_CONFIG = 1;
    private static final int PERMISSIONS_TO_START = 2;
    private static final int PERMISSIONS_TO_LIST = 3;
    private static final long REFRESH_MS = 500;

    private EditText config;
    private TextView status;
    private TextView message;
    private Handler main;
    private final Runnable refresh = new Runnable() {
        @Override
        public void run() {
            showStatus();
            main.postDelayed(this, REFRESH_MS);
        }
    };

    @Override
    protected void onCreate(Bundle saved) {
        super.onCreate(saved);
        main = new Handler(Looper.getMainLooper());
        String program = PhoneApp.program(this);

        LinearLayout column = new LinearLayout(this);
        column.setOrientation(LinearLayout.VERTICAL);
        int pad = dp(12);
        column.setPadding(pad, pad, pad, pad);

        TextView title = new TextView(this);
        title.setText("StarL: " + program.substring(program.lastIndexOf('.') + 1));
        title.setTextSize(22);
        column.addView(title);

        status = new TextView(this);
        status.setTypeface(Typeface.MONOSPACE);
        status.setPadding(0, dp(8), 0, dp(8));
        column.addView(status);

        // Two rows, the robot's and the config's: five buttons do not fit the width of a small phone.
        column.addView(row(button("Start", v -> start()), button("Stop", v -> stop()),
                button("Share trace", v -> shareTrace())));
        column.addView(row(button("Load…", v -> openConfig()), button("Pair", v -> pair()), button("Paired", v -> listPaired())));

        message = new TextView(this);
        message.setPadding(0, dp(8), 0, dp(8));
        column.addView(message);

        TextView label = new TextView(this);
        label.setText("Robot config (" + AppComponents.CONFIG_FILE + ", JSON, docs/deployment.md; put in your lab's "
                + "addresses, feed name and world):");
        column.addView(label);

        config = new EditText(this);
        config.setTypeface(Typeface.MONOSPACE);
        config.setTextSize(13);
        config.setInputType(InputType.TYPE_CLASS_TEXT | InputType.TYPE_TEXT_FLAG_MULTI_LINE
                | InputType.TYPE_TEXT_FLAG_NO_SUGGESTIONS);
        config.setGravity(Gravity.TOP);
        config.setMinLines(12);
        config.setHorizontallyScrolling(true);
        column.addView(config);

        ScrollView scroll = new ScrollView(this);
        // Android 15 draws apps under the system bars; this keeps the screen's content clear of them.
        scroll.setFitsSystemWindows(true);
        scroll.addView(column);
        setContentView(scroll);

        config.setText(initialConfig(program));
        say(permissions().explanation());
    }

    @Override
    protected void onResume() {
        super.onResume();
        main.post(refresh);
    }

    @Override
    protected void onPause() {
        main.removeCallbacks(refresh);
        super.onPause();
    }

    /** The config pushed to the app's shared folder, else the one last started, else a template. */
    private String initialConfig(String program) {
        File pushed = new File(PhoneApp.sharedFolder(this), AppComponents.CONFIG_FILE);
        File last = PhoneApp.configFile(this);
        for (File file : new File[] {pushed, last}) {
            if (file.isFile()) {
                try {
                    return PhoneApp.read(file);
                } catch (IOException e) {
                    say("cannot read " + file + ": " + e.getMessage());
                }
            }
        }
        return ConfigTemplate.text(program);
    }

    private void start() {
        String text = config.getText().toString();
        try {
            ConfigText.parse(text, PhoneApp.program(this), getFilesDir());
            PhoneApp.write(PhoneApp.configFile(this), text);
        } catch (ConfigText.BadConfig e) {
            say(e.getMessage());
            return;
        } catch (IOException e) {
            say("cannot keep the config: " + e.getMessage());
            return;
        }
        RuntimePermissions permissions = permissions();
        List<String> missing = permissions.missing();
        if (!missing.isEmpty()) {
            NewerApi.requestPermissions(this, missing.toArray(new String[0]), PERMISSIONS_TO_START);
            return;
        }
        startRobot();
    }

    private void startRobot() {
        say("starting; traces go to " + PhoneApp.sharedFolder(this));
        NewerApi.startForegroundService(this, new Intent(this, RobotService.class)
                .setAction(AppComponents.ACTION_START));
    }

    private void stop() {
        startService(new Intent(this, RobotService.class).setAction(AppComponents.ACTION_STOP));
    }

    /** The answer to {@link NewerApi#requestPermissions} (API 23's callback; the stubs predate it). */
    public void onRequestPermissionsResult(int requestCode, String[] names, int[] results) {
        RuntimePermissions permissions = permissions();
        say(permissions.explanation());
        if (requestCode == PERMISSIONS_TO_START && permissions.mayStart()) {
            startRobot();
        } else if (requestCode == PERMISSIONS_TO_LIST && permissions.mayStart()) {
            listPaired();
        }
    }

    private RuntimePermissions permissions() {
        return new RuntimePermissions(Build.VERSION.SDK_INT, name -> checkPermission(name, Process.myPid(),
                Process.myUid()) == PackageManager.PERMISSION_GRANTED);
    }

    private void openConfig() {
        Intent open = new Intent("android.intent.action.OPEN_DOCUMENT"); // Intent.ACTION_OPEN_DOCUMENT, API 19
        open.addCategory(Intent.CATEGORY_OPENABLE);
        open.setType("*/*");
        startActivityForResult(open, OPEN_CONFIG);
    }

    @Override
    protected void onActivityResult(int requestCode, int resultCode, Intent data) {
        if (requestCode != OPEN_CONFIG || resultCode != RESULT_OK || data == null || data.getData() == null) {
            return;
        }
        Uri uri = data.getData();
        try (InputStream in = getContentResolver().openInputStream(uri)) {
            config.setText(PhoneApp.read(in));
            say("loaded " + uri.getLastPathSegment());
        } catch (IOException | SecurityException e) {
            say("cannot read " + uri + ": " + e.getMessage());
        }
    }

    /**
     * Offers the current or last run's trace to any app that takes a file (mail, Drive, a file
     * manager): {@code ACTION_SEND} of its {@link TraceProvider} URI, readable by the app chosen
     * and by no other.
     */
    private void shareTrace() {
        TraceFiles traces = PhoneApp.traceFiles(this);
        File trace = PhoneApp.session(this).traceFile();
        if (trace == null) {
            trace = traces.lastRun(); // this process ran no robot: the trace of a run before the app restarted
        }
        if (trace == null || !trace.isFile()) {
            say("no trace to share yet: the robot has not run on this phone (Start makes one)");
            return;
        }
        Uri uri;
        try {
            uri = Uri.parse(ContentResolver.SCHEME_CONTENT + "://" + AppComponents.traceAuthority(getPackageName())
                    + traces.uriPath(trace));
        } catch (FileNotFoundException e) {
            say("cannot share the trace: " + e.getMessage());
            return;
        }
        String name = TraceFiles.displayName(trace);
        Intent send = new Intent(Intent.ACTION_SEND);
        send.setType(TraceFiles.MIME_TYPE);
        send.putExtra(Intent.EXTRA_STREAM, uri);
        send.putExtra(Intent.EXTRA_SUBJECT, "StarL trace " + name + " (" + PhoneApp.program(this) + ")");
        // A read grant goes with the URIs of the clip data: the chooser takes them from the target, then the app picked.
        send.setClipData(ClipData.newRawUri(name, uri));
        send.addFlags(Intent.FLAG_GRANT_READ_URI_PERMISSION);
        try {
            startActivity(Intent.createChooser(send, "Share " + name));
            say("sharing " + trace + (PhoneApp.session(this).status().live()
                    ? " (the robot runs: the trace as far as it is written; share after Stop for the whole run)" : ""));
        } catch (ActivityNotFoundException e) {
            say("no app on this phone takes a file to share; adb pull " + trace + " fetches it");
        }
    }

    /** The phone's paired devices, to copy the Create adapter's address into {@code bluetooth}. */
    /** Pairs with the adapter the config's {@code bluetooth} names, through the system's dialog. */
    private void pair() {
        PhoneConfig parsed;
        try {
            parsed = ConfigText.parse(config.getText().toString(), PhoneApp.program(this), getFilesDir());
        } catch (ConfigText.BadConfig e) {
            say(e.getMessage());
            return;
        }
        RuntimePermissions permissions = permissions();
        if (!permissions.mayStart()) {
            NewerApi.requestPermissions(this, permissions.missing().toArray(new String[0]), PERMISSIONS_TO_LIST);
            return;
        }
        BluetoothAdapter adapter = BluetoothAdapter.getDefaultAdapter();
        if (adapter == null || !adapter.isEnabled()) {
            say(adapter == null ? "this phone has no Bluetooth" : "Bluetooth is off: turn it on, then Pair again");
            return;
        }
        String address = parsed.bluetooth();
        if (!BluetoothAdapter.checkBluetoothAddress(address)) {
            say("config: bluetooth: " + address + " is not a Bluetooth address (like 00:06:66:4A:1B:2C)");
            return;
        }
        BluetoothDevice device = adapter.getRemoteDevice(address);
        if (device.getBondState() == BluetoothDevice.BOND_BONDED) {
            say(address + " is paired already: Start");
        } else if (NewerApi.createBond(device)) {
            say("pairing with " + address + ": confirm in the system's dialog (the adapter's PIN is usually 1234 "
                    + "or 0000), then Start");
        } else {
            say("could not start pairing with " + address + ": is the Create on and its adapter in reach? "
                    + "Or pair it in Settings > Bluetooth");
        }
    }

    private void listPaired() {
        RuntimePermissions permissions = permissions();
        if (!permissions.mayStart()) {
            NewerApi.requestPermissions(this, permissions.missing().toArray(new String[0]), PERMISSIONS_TO_LIST);
            return;
        }
        BluetoothAdapter adapter = BluetoothAdapter.getDefaultAdapter();
        if (adapter == null) {
            say("this phone has no Bluetooth");
            return;
        }
        if (!adapter.isEnabled()) {
            say("Bluetooth is off: turn it on, then pair the Create's adapter in Settings > Bluetooth");
            return;
        }
        StringBuilder text = new StringBuilder("Paired devices (\"bluetooth\": \"ADDRESS\"):");
        for (BluetoothDevice device : adapter.getBondedDevices()) {
            text.append('\n').append(device.getAddress()).append("  ").append(device.getName());
        }
        if (adapter.getBondedDevices().isEmpty()) {
            text.append("\nnone: pair the Create's adapter in Settings > Bluetooth first");
        }
        say(text.toString());
    }

    private void showStatus() {
        RobotSession session = PhoneApp.session(this);
        RobotStatus now = session.status();
        String text = StatusText.title(now);
        String facts = StatusText.text(now);
        File trace = session.traceFile();
        status.setText(text + (facts.isEmpty() ? "" : "\n" + facts) + (trace == null ? "" : "\ntrace: " + trace));
    }

    private void say(String text) {
        message.setText(text);
        if (!text.isEmpty()) {
            PhoneApp.log(text);
        }
    }

    private LinearLayout row(Button... buttons) {
        LinearLayout row = new LinearLayout(this);
        row.setOrientation(LinearLayout.HORIZONTAL);
        row.setGravity(Gravity.CENTER_VERTICAL);
        for (Button button : buttons) {
            row.addView(button);
        }
        return row;
    }

    private Button button(String text, View.OnClickListener action) {
        Button button = new Button(this);
        button.setText(text);
        button.setOnClickListener(action);
        return button;
    }

    private int dp(int value) {
        return Math.round(value * getResources().getDisplayMetrics().density);
    }
}
