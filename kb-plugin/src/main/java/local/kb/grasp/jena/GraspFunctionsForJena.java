package local.kb.grasp.jena;

import org.apache.jena.sparql.function.FunctionFactory;
import org.apache.jena.sparql.function.FunctionRegistry;

import local.kb.grasp.vocab.KBF;
import local.kb.grasp.vocab.MATH;
import local.kb.grasp.vocab.OFN;

/**
 * Registers the plugin's functions with Jena ARQ, so the product's query files run on Jena
 * too. Jena has the XPath {@code math:} functions built in; the Ontotext names are mapped
 * onto those built-ins (so {@code ofn:pow} ≡ Jena's {@code math:pow}), plus {@code ofn:toRadians}.
 */
public final class GraspFunctionsForJena {
    private GraspFunctionsForJena() {}

    /** Idempotent: registering twice replaces the entries with equal ones. */
    public static void register() {
        FunctionRegistry registry = FunctionRegistry.get();
        registry.put(KBF.FACE_AREA.stringValue(), JenaFaceArea.class);
        registry.put(KBF.OVERLAPPING_AREA.stringValue(), JenaOverlappingArea.class);
        registry.put(KBF.TRIANGLE_COORDINATES.stringValue(), JenaTriangleCoordinates.class);
        registry.put(KBF.OUTWARD_NORMAL_CELL.stringValue(), JenaOutwardNormalCell.class);
        registry.put(KBF.PARTNER_NORMAL_CELL.stringValue(), JenaPartnerNormalCell.class);
        registry.put(KBF.ANTIPARALLEL_GAP.stringValue(), JenaAntiparallelGap.class);
        registry.put(KBF.GRASP_PLAN.stringValue(), JenaGraspPlan.class);
        registry.put(KBF.PLAN_VALUE.stringValue(), JenaPlanValue.class);
        registry.put(KBF.RESTING_PLACEMENTS.stringValue(), JenaRestingPlacements.class);
        registry.put(KBF.PLACEMENT_VALUE.stringValue(), JenaPlacementValue.class);
        alias(registry, OFN.POW.stringValue(), MATH.POW.stringValue());
        alias(registry, OFN.SQRT.stringValue(), MATH.SQRT.stringValue());
        alias(registry, OFN.ACOS.stringValue(), MATH.ACOS.stringValue());
        registry.put(OFN.TO_RADIANS.stringValue(), JenaToRadians.class);
    }

    private static void alias(FunctionRegistry registry, String name, String builtIn) {
        FunctionFactory factory = registry.get(builtIn);
        if (factory == null) {
            throw new IllegalStateException("Jena lacks its built-in " + builtIn);
        }
        registry.put(name, factory);
    }
}
