package org.starl.platforms.android.app;

import android.app.Activity;
import android.app.Notification;
import android.app.NotificationManager;
import android.app.Service;
import android.bluetooth.BluetoothDevice;
import android.content.Context;
import android.content.Intent;
import android.os.Build;
import java.lang.reflect.Constructor;
import java.lang.reflect.InvocationTargetException;

/**
 * The one place where the app calls Android API newer than the stubs it is compiled against
 * ({@code com.google.android:android:4.1.1.4}, API 16), by reflection. The app installs on API
 * 26 and later only, so every method named here exists on the phone except those guarded by
 * {@link Build.VERSION#SDK_INT}; a failure is a bug and is thrown as such, never hidden.
 *
 * <table>
 *   <caption>what is called, and from which API level</caption>
 *   <tr><td>{@code BluetoothDevice.createBond}</td><td>19</td></tr>
 *   <tr><td>{@code Activity.requestPermissions}</td><td>23</td></tr>
 *   <tr><td>{@code NotificationChannel}, {@code NotificationManager.createNotificationChannel}</td><td>26</td></tr>
 *   <tr><td>{@code Notification.Builder(Context, String channelId)}</td><td>26</td></tr>
 *   <tr><td>{@code Context.startForegroundService}</td><td>26</td></tr>
 *   <tr><td>{@code Service.startForeground(int, Notification, int type)}</td><td>29</td></tr>
 * </table>
 */
final class NewerApi {
    /** {@code ServiceInfo.FOREGROUND_SERVICE_TYPE_CONNECTED_DEVICE}, the type the manifest declares. */
    static final int FOREGROUND_SERVICE_TYPE_CONNECTED_DEVICE = 0x10;
    /** {@code NotificationManager.IMPORTANCE_LOW}: shown, without a sound. */
    private static final int IMPORTANCE_LOW = 2;
    /** {@code PendingIntent.FLAG_IMMUTABLE} (API 23), required from API 31. */
    static final int FLAG_IMMUTABLE = 0x04000000;

    private NewerApi() {
    }

    /**
     * Starts pairing with {@code device}: the system shows its pairing dialog (the PIN of the
     * Create's adapter); false if pairing could not be started.
     */
    static boolean createBond(BluetoothDevice device) {
        return (Boolean) call(device, BluetoothDevice.class, "createBond", new Class<?>[0]);
    }

    /** Asks the user for {@code permissions}; the answer comes to the activity's {@code onRequestPermissionsResult}. */
    static void requestPermissions(Activity activity, String[] permissions, int requestCode) {
        call(activity, Activity.class, "requestPermissions", new Class<?>[] {String[].class, int.class},
                permissions, requestCode);
    }

    /** Makes the notification channel {@code id} (again, harmlessly, if it exists). */
    static void createChannel(Context context, String id, String name) {
        try {
            Class<?> channelClass = Class.forName("android.app.NotificationChannel");
            Object channel = channelClass.getConstructor(String.class, CharSequence.class, int.class)
                    .newInstance(id, name, IMPORTANCE_LOW);
            NotificationManager manager = (NotificationManager) context.getSystemService(Context.NOTIFICATION_SERVICE);
            call(manager, NotificationManager.class, "createNotificationChannel", new Class<?>[] {channelClass},
                    channel);
        } catch (ClassNotFoundException | NoSuchMethodException | InstantiationException | IllegalAccessException e) {
            throw new IllegalStateException("NotificationChannel of API 26 is missing", e);
        } catch (InvocationTargetException e) {
            throw rethrow(e);
        }
    }

    /** A notification builder on channel {@code channelId}. */
    static Notification.Builder notificationBuilder(Context context, String channelId) {
        try {
            Constructor<Notification.Builder> constructor = Notification.Builder.class.getConstructor(Context.class,
                    String.class);
            return constructor.newInstance(context, channelId);
        } catch (NoSuchMethodException | InstantiationException | IllegalAccessException e) {
            throw new IllegalStateException("Notification.Builder(Context, String) of API 26 is missing", e);
        } catch (InvocationTargetException e) {
            throw rethrow(e);
        }
    }

    /** Starts {@code service} as one that will call {@code startForeground} within seconds. */
    static void startForegroundService(Context context, Intent service) {
        call(context, Context.class, "startForegroundService", new Class<?>[] {Intent.class}, service);
    }

    /** Makes {@code service} a foreground service of the connected-device type, showing {@code notification}. */
    static void startForeground(Service service, int id, Notification notification) {
        if (Build.VERSION.SDK_INT >= 29) {
            call(service, Service.class, "startForeground", new Class<?>[] {int.class, Notification.class, int.class},
                    id, notification, FOREGROUND_SERVICE_TYPE_CONNECTED_DEVICE);
        } else {
            service.startForeground(id, notification);
        }
    }

    private static Object call(Object target, Class<?> owner, String name, Class<?>[] types, Object... arguments) {
        try {
            return owner.getMethod(name, types).invoke(target, arguments);
        } catch (NoSuchMethodException | IllegalAccessException e) {
            throw new IllegalStateException(owner.getName() + "." + name + " is missing at API " + Build.VERSION.SDK_INT,
                    e);
        } catch (InvocationTargetException e) {
            throw rethrow(e);
        }
    }

    /** The exception the called method threw, as it was (SecurityException, IllegalStateException, ...). */
    private static RuntimeException rethrow(InvocationTargetException e) {
        Throwable cause = e.getCause();
        if (cause instanceof RuntimeException) {
            return (RuntimeException) cause;
        }
        if (cause instanceof Error) {
            throw (Error) cause;
        }
        return new IllegalStateException(cause);
    }
}
