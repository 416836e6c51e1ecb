package local.kb.grasp.poses;

import org.junit.jupiter.api.Test;

class PlanSmokeTest {
    public static void main(String[] args) {
        try (PlanningStore kb = new PlanningStore()) {
            for (int round = 0; round < 4; round++) {
                for (String part : PlanningStore.DEMO_PARTS) {
                    long t = System.nanoTime();
                    kb.select(kb.files.read("planning/matches.rq").replaceFirst("(?s)SELECT .*?WHERE", "SELECT DISTINCT ?object ?gripper ?graspCapI ?geoCondI (STRLEN(<http://kb.local/rest/kb/functions#graspPlan>(?object, ?gripper, ?graspCapI, ?geoCondI, 0, 0, -1, 40)) AS ?plan) WHERE")
                        + "\nVALUES (?object ?gripper) { (<" + PlanningStore.GRASP + part + "> <" + PlanningStore.SCHUNK + ">) }");
                    long t1 = System.nanoTime();
                    kb.plan(PlanningStore.GRASP + part, PlanningStore.SCHUNK);
                    System.out.printf("%s function %.0f ms, plan.ru %.0f ms%n", part, (t1 - t) / 1e6, (System.nanoTime() - t1) / 1e6);
                }
            }
        }
    }

    @Test
    void runs() {
        main(new String[0]);
    }
}
