package org.starl.sim.view;

import java.awt.BorderLayout;
import java.awt.Font;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.util.Arrays;
import java.util.Locale;
import java.util.Map;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSlider;
import javax.swing.JTextArea;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.WindowConstants;

/**
 * The window of the live view and of the replay: the world, the controls (pause, step, speed,
 * the selected robot's radio; a time slider for a replay) and the selected robot's variables.
 * Everything here runs on the Swing thread; a timer pulls the latest snapshot 30 times a second.
 */
final class ViewerWindow {
    private static final int REFRESH_MS = 33;
    private static final int SLIDER_STEPS = 1000;
    private static final String[] SPEEDS = {"0.25x", "0.5x", "1x", "2x", "5x", "10x", "100x", "max"};

    final JFrame frame;
    final WorldView world;
    final JButton pause = new JButton("Pause");
    final JButton step = new JButton("Step");
    final JButton radio = new JButton("Radio off");
    final JComboBox<String> speed = new JComboBox<>(SPEEDS);
    final JTextArea variables = new JTextArea(20, 28);
    private final JLabel clock = new JLabel();
    final JSlider slider = new JSlider(0, SLIDER_STEPS, 0);
    private final RunControls controls;
    private final Timer timer;
    private boolean sliderMoving;

    private ViewerWindow(String title, RunControls controls) {
        this.controls = controls;
        frame = new JFrame(title);
        world = new WorldView(controls.latest());
        frame.setDefaultCloseOperation(WindowConstants.DISPOSE_ON_CLOSE);
        JPanel bar = new JPanel();
        bar.add(pause);
        bar.add(step);
        bar.add(new JLabel("speed"));
        bar.add(speed);
        String initial = speedName(controls.speed());
        if (!Arrays.asList(SPEEDS).contains(initial)) {
            // A --speed that is not among the choices becomes one.
            speed.addItem(initial);
        }
        speed.setSelectedItem(initial);
        controls.radios().ifPresent(radios -> {
            bar.add(radio);
            radio.setEnabled(false);
            radio.addActionListener(e -> {
                if (world.selected() >= 0) {
                    radios.toggle(world.selected());
                }
            });
        });
        clock.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 13));
        bar.add(clock);
        frame.add(bar, BorderLayout.NORTH);
        frame.add(world, BorderLayout.CENTER);
        variables.setEditable(false);
        variables.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 12));
        variables.setText("Click a robot to see its variables.");
        frame.add(new JScrollPane(variables), BorderLayout.EAST);
        controls.timeline().ifPresent(timeline -> {
            slider.addChangeListener(e -> {
                if (!sliderMoving) {
                    timeline.seek(slider.getValue() * timeline.endS() / SLIDER_STEPS);
                    refresh();
                }
            });
            frame.add(slider, BorderLayout.SOUTH);
        });
        pause.addActionListener(e -> {
            controls.setPaused(!controls.paused());
            refresh();
        });
        step.addActionListener(e -> {
            controls.step();
            refresh();
        });
        speed.addActionListener(e -> controls.setSpeed(parseSpeed((String) speed.getSelectedItem())));
        world.onSelect(id -> {
            radio.setEnabled(id >= 0);
            refresh();
        });
        frame.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosed(WindowEvent e) {
                timer.stop();
                controls.closed();
            }
        });
        timer = new Timer(REFRESH_MS, e -> {
            controls.tick();
            refresh();
        });
        frame.pack();
        frame.setLocationByPlatform(true);
    }

    /** Builds and shows the window for {@code controls} on the Swing thread; returns at once. */
    static void show(String title, RunControls controls) {
        SwingUtilities.invokeLater(() -> open(title, controls));
    }

    /** Builds and shows the window; on the Swing thread. */
    static ViewerWindow open(String title, RunControls controls) {
        ViewerWindow window = new ViewerWindow(title, controls);
        window.frame.setVisible(true);
        window.timer.start();
        return window;
    }

    void refresh() {
        Snapshot s = controls.latest();
        world.show(s);
        pause.setText(controls.paused() ? "Run" : "Pause");
        clock.setText(String.format(Locale.ROOT, "t = %8.2f s  %s", s.tS(), s.status()));
        controls.timeline().ifPresent(timeline -> {
            sliderMoving = true;
            slider.setValue((int) Math.round(s.tS() / Math.max(1e-9, timeline.endS()) * SLIDER_STEPS));
            sliderMoving = false;
        });
        int id = world.selected();
        Snapshot.Robot robot = s.robots().stream().filter(r -> r.id() == id).findFirst().orElse(null);
        if (robot == null) {
            return;
        }
        radio.setText(robot.radioOn() ? "Radio off" : "Radio on");
        StringBuilder text = new StringBuilder();
        text.append("robot ").append(robot.id()).append(" (").append(robot.platform()).append(")\n");
        text.append(String.format(Locale.ROOT, "x %.0f  y %.0f  z %.0f mm%n", robot.x(), robot.y(), robot.z()));
        text.append("radio ").append(robot.radioOn() ? "on" : "off").append(robot.crashed() ? ", crashed" : "")
                .append("\n\n");
        for (Map.Entry<String, String> entry : robot.variables().entrySet()) {
            text.append(entry.getKey()).append(" = ").append(entry.getValue()).append('\n');
        }
        if (!text.toString().equals(variables.getText())) {
            variables.setText(text.toString());
        }
    }

    static String speedName(double speed) {
        if (Double.isInfinite(speed)) {
            return "max";
        }
        String name = (speed == Math.rint(speed) ? String.valueOf((long) speed) : String.valueOf(speed)) + "x";
        return name;
    }

    static double parseSpeed(String name) {
        return name.equals("max") ? Double.POSITIVE_INFINITY : Double.parseDouble(name.substring(0, name.length() - 1));
    }
}
