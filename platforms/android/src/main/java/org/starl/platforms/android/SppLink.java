package org.starl.platforms.android;

import android.bluetooth.BluetoothAdapter;
import android.bluetooth.BluetoothDevice;
import android.bluetooth.BluetoothSocket;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.util.UUID;

/**
 * The phone's serial line to the Create: a Bluetooth SPP (RFCOMM) connection to the
 * Create's Bluetooth serial adapter, as an InputStream/OutputStream pair for the
 * {@link org.starl.platforms.irobotcreate.driver.CreateDriver}. The phone must be paired with
 * the adapter and hold the Bluetooth permission (docs/deployment.md).
 */
public final class SppLink implements AutoCloseable {
    /** The Serial Port Profile's service UUID (the Bluetooth assigned number 0x1101). */
    public static final UUID SPP_UUID = UUID.fromString("00001101-0000-1000-8000-00805F9B34FB");

    private final BluetoothSocket socket;

    private SppLink(BluetoothSocket socket) {
        this.socket = socket;
    }

    /**
     * Connects to the adapter at {@code macAddress} (e.g. {@code 00:06:66:4A:1B:2C}).
     *
     * @throws IOException if the phone has no Bluetooth, it is off, or the connection fails
     */
    public static SppLink connect(String macAddress) throws IOException {
        BluetoothAdapter adapter = BluetoothAdapter.getDefaultAdapter();
        if (adapter == null) {
            throw new IOException("this device has no Bluetooth adapter");
        }
        if (!adapter.isEnabled()) {
            throw new IOException("Bluetooth is off");
        }
        if (!BluetoothAdapter.checkBluetoothAddress(macAddress)) {
            throw new IOException("not a Bluetooth address: " + macAddress);
        }
        BluetoothDevice device = adapter.getRemoteDevice(macAddress);
        // Discovery slows a connection down and makes it unreliable. From Android 12 cancelling it
        // needs BLUETOOTH_SCAN, which the app does not ask for: then discovery is left as it is.
        try {
            adapter.cancelDiscovery();
        } catch (SecurityException e) {
            // not allowed to cancel: connect anyway
        }
        BluetoothSocket socket = device.createRfcommSocketToServiceRecord(SPP_UUID);
        try {
            socket.connect();
        } catch (IOException e) {
            socket.close();
            throw new IOException("cannot connect to " + macAddress + " over SPP: " + e.getMessage(), e);
        }
        return new SppLink(socket);
    }

    /** Bytes from the Create. */
    public InputStream in() throws IOException {
        return socket.getInputStream();
    }

    /** Bytes to the Create. */
    public OutputStream out() throws IOException {
        return socket.getOutputStream();
    }

    /** Closes the connection. */
    @Override
    public void close() throws IOException {
        socket.close();
    }
}
