package local.kb.grasp.jena;

import java.util.List;

import org.apache.jena.sparql.expr.NodeValue;

import local.kb.grasp.brep.FaceGeometry;
import local.kb.grasp.brep.NormalCells;

/** {@code kbf:outwardNormalCell(?face, ?toleranceDegrees)} for Jena: as {@link local.kb.grasp.functions.OutwardNormalCell}. */
public final class JenaOutwardNormalCell extends JenaFaceFunction {
    public JenaOutwardNormalCell() {
        super(1, 1);
    }

    @Override
    NodeValue value(List<FaceGeometry> faces, double[] numbers) {
        return NodeValue.makeString(NormalCells.cell(faces.get(0), numbers[0]));
    }
}
