package local.kb.grasp.export;

import java.time.Instant;
import java.util.Map;

import org.eclipse.rdf4j.repository.RepositoryConnection;

import local.kb.grasp.sparql.SparqlFiles;

/**
 * The export of a part's executable grasps with one gripper for robot programs (docs/robot-export.md):
 * {@code moveit_msgs/msg/Grasp} messages as JSON or YAML, or the minimal pick task of one grasp
 * as JSON (docs/robot-export.md). Reads the store with the files of {@code sparql/}; changes nothing.
 */
public final class GraspExport {
    private final RepositoryConnection connection;
    private final SparqlFiles files;
    private final int timeoutSeconds;

    /** With {@code timeoutSeconds} as each query's limit (0: none). */
    public GraspExport(RepositoryConnection connection, SparqlFiles files, int timeoutSeconds) {
        this.connection = connection;
        this.files = files;
        this.timeoutSeconds = timeoutSeconds;
    }

    /** What the store holds for the pair; {@link UnknownSubjectException} for an unknown part or gripper. */
    public GraspHandover read(String object, String gripper) {
        return new HandoverReader(connection, files, timeoutSeconds).read(object, gripper);
    }

    /**
     * The export in {@code format}: the grasps (JSON, YAML), or the pick task ({@link ExportFormat#TASK})
     * of {@code pose} (null: the saved grasp, else the best).
     */
    public ExportDocument export(String object, String gripper, ExportFormat format, String pose, Instant exportedAt) {
        GraspHandover h = read(object, gripper);
        Map<String, Object> tree = format == ExportFormat.TASK
                ? PickTask.document(h, pose, exportedAt)
                : MoveItGrasps.document(h, exportedAt);
        return new ExportDocument(format.write(tree), format.mediaType(), fileName(h, format));
    }

    /** {@code <part>-<gripper>-grasps.json} from the local names, kept to letters, digits, '.', '_' and '-'. */
    static String fileName(GraspHandover h, ExportFormat format) {
        return safe(h.part().localName()) + "-" + safe(h.gripper().localName()) + "-" + format.fileSuffix();
    }

    private static String safe(String name) {
        String s = name.replaceAll("[^A-Za-z0-9._-]+", "_");
        return s.isEmpty() ? "part" : s;
    }
}
