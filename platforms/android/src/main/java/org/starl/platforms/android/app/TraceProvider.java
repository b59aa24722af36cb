package org.starl.platforms.android.app;

import android.content.ContentProvider;
import android.content.ContentValues;
import android.database.Cursor;
import android.database.MatrixCursor;
import android.net.Uri;
import android.os.ParcelFileDescriptor;
import java.io.File;
import java.io.FileNotFoundException;

/**
 * Shares the trace files with other apps (mail, Drive, a file manager), the standard way
 * without AndroidX: {@code content://PACKAGE.traces/robot0.jsonl}. The provider is not
 * exported; an app reads a trace only through the URI grant of the activity's Share intent,
 * and only read-only. Which file a URI names, and what is refused, is {@link TraceFiles}'s;
 * this class is the Android glue.
 */
public final class TraceProvider extends ContentProvider {
    @Override
    public boolean onCreate() {
        return true;
    }

    @Override
    public ParcelFileDescriptor openFile(Uri uri, String mode) throws FileNotFoundException {
        TraceFiles.checkReadOnly(mode);
        return ParcelFileDescriptor.open(traces().file(uri.getPath()), ParcelFileDescriptor.MODE_READ_ONLY);
    }

    /** The trace's display name and size, which receiving apps ask for before they read it. */
    @Override
    public Cursor query(Uri uri, String[] projection, String selection, String[] selectionArgs, String sortOrder) {
        File trace;
        try {
            trace = traces().file(uri.getPath());
        } catch (FileNotFoundException e) {
            // query throws no checked exception; an IllegalArgumentException reaches the asking app with its message.
            throw new IllegalArgumentException(e.getMessage(), e);
        }
        String[] columns = TraceFiles.columns(projection);
        MatrixCursor cursor = new MatrixCursor(columns, 1);
        cursor.addRow(TraceFiles.row(columns, trace));
        return cursor;
    }

    @Override
    public String getType(Uri uri) {
        return TraceFiles.mimeType(uri.getPath());
    }

    @Override
    public Uri insert(Uri uri, ContentValues values) {
        throw new UnsupportedOperationException("the traces are shared read-only: no insert");
    }

    @Override
    public int update(Uri uri, ContentValues values, String selection, String[] selectionArgs) {
        throw new UnsupportedOperationException("the traces are shared read-only: no update");
    }

    @Override
    public int delete(Uri uri, String selection, String[] selectionArgs) {
        throw new UnsupportedOperationException("the traces are shared read-only: no delete");
    }

    private TraceFiles traces() {
        return PhoneApp.traceFiles(getContext());
    }
}
