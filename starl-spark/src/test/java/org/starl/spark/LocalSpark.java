package org.starl.spark;

import org.apache.spark.sql.SparkSession;

/**
 * The tests' Spark: in this JVM, two worker threads, bound to the loopback address, no web UI.
 * One session for every test class of the run (starting Spark takes seconds).
 */
final class LocalSpark {
    private static SparkSession session;

    private LocalSpark() {
    }

    static synchronized SparkSession session() {
        if (session == null) {
            session = SparkSession.builder()
                    .master("local[2]")
                    .appName("starl-spark tests")
                    .config("spark.driver.bindAddress", "127.0.0.1")
                    .config("spark.driver.host", "127.0.0.1")
                    .config("spark.ui.enabled", false)
                    .config("spark.sql.shuffle.partitions", 2)
                    // The results table has some forty columns; plans of it are logged whole.
                    .config("spark.sql.debug.maxToStringFields", 200)
                    .getOrCreate();
        }
        return session;
    }
}
