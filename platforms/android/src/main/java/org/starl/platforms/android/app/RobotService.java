package org.starl.platforms.android.app;

import android.app.Notification;
import android.app.NotificationManager;
import android.app.PendingIntent;
import android.app.Service;
import android.content.Context;
import android.content.Intent;
import android.net.wifi.WifiManager;
import android.os.Handler;
import android.os.IBinder;
import android.os.Looper;
import android.os.PowerManager;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import org.starl.platforms.android.PhoneConfig;
import org.starl.runtime.program.ProgramFactory;

/**
 * The foreground service that runs the robot: it survives the screen turning off and the
 * activity going away, keeps the processor and Wi-Fi awake while the robot runs, and shows
 * the robot's state in its notification, with a Stop action that halts the Create (drive 0,
 * then passive). The logic is {@link RobotSession}'s; this class is the Android glue.
 */
public final class RobotService extends Service {
    private static final String CHANNEL = "robot";
    private static final int NOTIFICATION_ID = 1;
    private static final long REFRESH_MS = 1000;

    private final ExecutorService worker = Executors.newSingleThreadExecutor();
    private Handler main;
    private PowerManager.WakeLock wakeLock;
    private WifiManager.WifiLock wifiLock;
    private boolean foreground;
    /** True from a start request until its worker task has run: the session may not say CONNECTING yet. */
    private volatile boolean starting;
    private final Runnable refresh = new Runnable() {
        @Override
        public void run() {
            RobotStatus status = PhoneApp.session(RobotService.this).status();
            if (foreground) {
                notificationManager().notify(NOTIFICATION_ID, notification(status));
            }
            if (status.live()) {
                main.postDelayed(this, REFRESH_MS);
            } else if (starting) {
                main.postDelayed(this, REFRESH_MS);
            } else if (foreground) {
                finish(status);
            }
        }
    };

    @Override
    public void onCreate() {
        super.onCreate();
        main = new Handler(Looper.getMainLooper());
        NewerApi.createChannel(this, CHANNEL, "Robot");
    }

    @Override
    public int onStartCommand(Intent intent, int flags, int startId) {
        String action = intent == null ? null : intent.getAction();
        RobotSession session = PhoneApp.session(this);
        if (AppComponents.ACTION_START.equals(action)) {
            // Within seconds of startForegroundService, or the system stops the app.
            NewerApi.startForeground(this, NOTIFICATION_ID, notification(session.status()));
            foreground = true;
            hold();
            starting = true;
            worker.execute(this::startRobot);
            main.removeCallbacks(refresh);
            main.postDelayed(refresh, REFRESH_MS);
        } else if (AppComponents.ACTION_STOP.equals(action)) {
            worker.execute(() -> session.stop("stopped from the phone"));
            if (!foreground) {
                stopSelf();
            }
        }
        // Never restarted by the system on its own: a robot starts only when a person says so.
        return START_NOT_STICKY;
    }

    private void startRobot() {
        RobotSession session = PhoneApp.session(this);
        try {
            String program = PhoneApp.program(this);
            PhoneConfig config = ConfigText.parse(PhoneApp.read(PhoneApp.configFile(this)), program, getFilesDir());
            session.start(config, ProgramFactory.ofClass(Class.forName(program)));
        } catch (ConfigText.BadConfig | java.io.IOException | ClassNotFoundException | RuntimeException e) {
            PhoneApp.log("cannot start the robot: " + e);
            session.notStarted(e.getMessage() == null ? e.toString() : e.getMessage());
        } finally {
            starting = false;
        }
    }

    /** The robot is over: the notification stays (not ongoing) to say how it ended; the service goes. */
    private void finish(RobotStatus status) {
        release();
        stopForeground(true);
        foreground = false;
        if (status.state() == RobotStatus.State.FAILED) {
            notificationManager().notify(NOTIFICATION_ID + 1, notification(status));
        }
        stopSelf();
    }

    @Override
    public void onDestroy() {
        main.removeCallbacks(refresh);
        RobotSession session = PhoneApp.session(this);
        worker.execute(() -> session.stop("the service was stopped"));
        worker.shutdown();
        release();
        super.onDestroy();
    }

    @Override
    public IBinder onBind(Intent intent) {
        return null;
    }

    private Notification notification(RobotStatus status) {
        Intent open = new Intent(this, StarlActivity.class);
        Intent stop = new Intent(this, RobotService.class).setAction(AppComponents.ACTION_STOP);
        String text = StatusText.text(status);
        Notification.Builder builder = NewerApi.notificationBuilder(this, CHANNEL)
                .setSmallIcon(android.R.drawable.stat_sys_data_bluetooth)
                .setContentTitle(StatusText.title(status))
                .setContentText(text.isEmpty() ? "StarL" : text.split("\n")[0])
                .setStyle(new Notification.BigTextStyle().bigText(text))
                .setOngoing(status.live())
                .setContentIntent(PendingIntent.getActivity(this, 0, open, NewerApi.FLAG_IMMUTABLE));
        if (status.live()) {
            builder.addAction(android.R.drawable.ic_media_pause, "Stop",
                    PendingIntent.getService(this, 1, stop, NewerApi.FLAG_IMMUTABLE));
        }
        return builder.build();
    }

    private NotificationManager notificationManager() {
        return (NotificationManager) getSystemService(Context.NOTIFICATION_SERVICE);
    }

    /** Keeps the processor running and Wi-Fi at full power with the screen off: the robot's loop and its peers need both. */
    private void hold() {
        if (wakeLock == null) {
            wakeLock = ((PowerManager) getSystemService(Context.POWER_SERVICE))
                    .newWakeLock(PowerManager.PARTIAL_WAKE_LOCK, "starl:robot");
            wakeLock.acquire();
        }
        if (wifiLock == null) {
            WifiManager wifi = (WifiManager) getApplicationContext().getSystemService(Context.WIFI_SERVICE);
            if (wifi != null) {
                wifiLock = wifi.createWifiLock(WifiManager.WIFI_MODE_FULL_HIGH_PERF, "starl:robot");
                wifiLock.acquire();
            }
        }
    }

    private void release() {
        if (wakeLock != null) {
            wakeLock.release();
            wakeLock = null;
        }
        if (wifiLock != null) {
            wifiLock.release();
            wifiLock = null;
        }
    }
}
