package local.kb.grasp.server;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.zip.GZIPInputStream;
import java.util.zip.ZipEntry;
import java.util.zip.ZipInputStream;

/**
 * Gzip and zip uploads, as RDF4J's {@code RepositoryConnection.add(InputStream, …)} accepts them: RDF4J's client
 * sends such a file unchanged and the server unpacks it. What a file unpacks to is limited, so that a small
 * "zip bomb" cannot fill the server's memory.
 */
final class CompressedDocuments {
    /** At most this much RDF from one compressed upload. */
    static final long MAX_UNPACKED_BYTES = 512L * 1024 * 1024;

    record Entry(String name, byte[] bytes) {
    }

    private CompressedDocuments() {
    }

    static boolean isGzip(byte[] b) {
        return b.length >= 2 && (b[0] & 0xff) == 0x1f && (b[1] & 0xff) == 0x8b;
    }

    static boolean isZip(byte[] b) {
        return b.length >= 4 && b[0] == 'P' && b[1] == 'K' && b[2] == 3 && b[3] == 4;
    }

    static byte[] gunzip(byte[] body) {
        try (InputStream in = new GZIPInputStream(new ByteArrayInputStream(body))) {
            return readLimited(in, new long[] {0});
        } catch (IOException e) {
            throw new ApiException(400, ErrorResponses.MALFORMED_DATA, "malformed RDF: the gzip data is broken: "
                    + e.getMessage(), -1, -1);
        }
    }

    /** The files of a zip archive (folders skipped), in archive order. */
    static List<Entry> unzip(byte[] body) {
        List<Entry> entries = new ArrayList<>();
        long[] total = {0};
        try (ZipInputStream in = new ZipInputStream(new ByteArrayInputStream(body))) {
            for (ZipEntry e = in.getNextEntry(); e != null; e = in.getNextEntry()) {
                if (!e.isDirectory()) entries.add(new Entry(e.getName(), readLimited(in, total)));
            }
        } catch (IOException e) {
            throw new ApiException(400, ErrorResponses.MALFORMED_DATA, "malformed RDF: the zip archive is broken: "
                    + e.getMessage(), -1, -1);
        }
        return entries;
    }

    private static byte[] readLimited(InputStream in, long[] total) throws IOException {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        byte[] buffer = new byte[64 * 1024];
        for (int n; (n = in.read(buffer)) > 0; ) {
            total[0] += n;
            if (total[0] > MAX_UNPACKED_BYTES) {
                throw new ApiException(413, "the compressed upload unpacks to more than " + MAX_UNPACKED_BYTES
                        + " bytes; nothing was changed");
            }
            out.write(buffer, 0, n);
        }
        return out.toByteArray();
    }
}
