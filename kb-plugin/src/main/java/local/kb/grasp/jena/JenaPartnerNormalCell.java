package local.kb.grasp.jena;

import java.util.List;

import org.apache.jena.sparql.expr.NodeValue;

import local.kb.grasp.brep.FaceGeometry;
import local.kb.grasp.brep.NormalCells;

/** {@code kbf:partnerNormalCell(?face, ?toleranceDegrees, ?corner)} for Jena: as {@link local.kb.grasp.functions.PartnerNormalCell}. */
public final class JenaPartnerNormalCell extends JenaFaceFunction {
    public JenaPartnerNormalCell() {
        super(1, 2);
    }

    @Override
    NodeValue value(List<FaceGeometry> faces, double[] numbers) {
        if (numbers[1] != Math.rint(numbers[1])) {
            throw new org.apache.jena.sparql.expr.ExprEvalException("kbf:partnerNormalCell: the corner must be an integer 0..7");
        }
        return NodeValue.makeString(NormalCells.partnerCell(faces.get(0), numbers[0], (int) numbers[1]));
    }
}
