package local.kb.grasp.jena;

import java.util.List;

import org.apache.jena.sparql.expr.NodeValue;

import local.kb.grasp.brep.FaceGeometry;
import local.kb.grasp.brep.NormalCells;

/** {@code kbf:antiparallelGap(?face1, ?face2, ?toleranceDegrees)} for Jena: as {@link local.kb.grasp.functions.AntiparallelGap}. */
public final class JenaAntiparallelGap extends JenaFaceFunction {
    public JenaAntiparallelGap() {
        super(2, 1);
    }

    @Override
    NodeValue value(List<FaceGeometry> faces, double[] numbers) {
        return NodeValue.makeDouble(NormalCells.antiparallelGap(faces.get(0), faces.get(1), numbers[0]));
    }
}
