package org.starl.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * A bridge in the test's namespace and one network namespace per robot, each joined to the
 * bridge by a veth pair: robot {@code i} is 10.77.0.{i+1}, the test (position server) is
 * 10.77.0.254. Made with {@code ip}, removed by {@link #close()}.
 */
final class Netns implements AutoCloseable {
    static final String HOST = "10.77.0.254";

    private final String tag;
    private final int robots;
    private final List<String> namespaces = new ArrayList<>();
    private boolean bridge;

    private Netns(String tag, int robots) {
        this.tag = tag;
        this.robots = robots;
    }

    /** Why namespaces cannot be made here, or null if they can. */
    static String unavailable() {
        try {
            String name = "starlprobe" + ProcessHandle.current().pid() % 100000;
            String add = ip("netns", "add", name);
            if (add != null) {
                return "ip netns add failed: " + add;
            }
            ip("netns", "del", name);
            return null;
        } catch (IOException e) {
            return "the ip command cannot run: " + e.getMessage();
        }
    }

    static Netns create(int robots) throws IOException {
        Netns net = new Netns("st" + ProcessHandle.current().pid() % 10000, robots);
        try {
            net.build();
        } catch (IOException | RuntimeException e) {
            net.close();
            throw e;
        }
        return net;
    }

    private void build() throws IOException {
        must("link", "add", bridgeName(), "type", "bridge");
        bridge = true;
        must("addr", "add", HOST + "/24", "dev", bridgeName());
        must("link", "set", bridgeName(), "up");
        for (int i = 0; i < robots; i++) {
            String ns = namespace(i);
            must("netns", "add", ns);
            namespaces.add(ns);
            must("link", "add", hostEnd(i), "type", "veth", "peer", "name", tag + "p" + i);
            must("link", "set", tag + "p" + i, "netns", ns);
            must("link", "set", hostEnd(i), "master", bridgeName());
            must("link", "set", hostEnd(i), "up");
            must("netns", "exec", ns, "ip", "addr", "add", address(i) + "/24", "dev", tag + "p" + i);
            must("netns", "exec", ns, "ip", "link", "set", tag + "p" + i, "up");
            must("netns", "exec", ns, "ip", "link", "set", "lo", "up");
        }
    }

    String namespace(int i) {
        return tag + "ns" + i;
    }

    static String address(int i) {
        return "10.77.0." + (i + 1);
    }

    private String bridgeName() {
        return tag + "br";
    }

    private String hostEnd(int i) {
        return tag + "v" + i;
    }

    /** Cuts robot {@code i}'s link (its veth goes down). */
    void cut(int i) throws IOException {
        must("link", "set", hostEnd(i), "down");
    }

    /** Restores robot {@code i}'s link. */
    void restore(int i) throws IOException {
        must("link", "set", hostEnd(i), "up");
    }

    /** What runs a command inside robot {@code i}'s namespace. */
    List<String> exec(int i) {
        return List.of("ip", "netns", "exec", namespace(i));
    }

    @Override
    public void close() throws IOException {
        for (String ns : namespaces) {
            ip("netns", "del", ns);
        }
        if (bridge) {
            ip("link", "del", bridgeName());
        }
    }

    private static void must(String... args) throws IOException {
        String failure = ip(args);
        if (failure != null) {
            throw new IOException("ip " + String.join(" ", args) + ": " + failure);
        }
    }

    /** Runs ip; null if it succeeded, else its output. */
    private static String ip(String... args) throws IOException {
        List<String> command = new ArrayList<>();
        command.add("ip");
        command.addAll(List.of(args));
        Process process = new ProcessBuilder(command).redirectErrorStream(true).start();
        String output = new String(process.getInputStream().readAllBytes(), StandardCharsets.UTF_8).trim();
        try {
            if (!process.waitFor(10, TimeUnit.SECONDS)) {
                process.destroyForcibly();
                return "timed out";
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return "interrupted";
        }
        return process.exitValue() == 0 ? null : output.isEmpty() ? "exit " + process.exitValue() : output;
    }
}
