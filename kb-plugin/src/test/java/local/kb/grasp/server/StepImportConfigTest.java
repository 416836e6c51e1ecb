package local.kb.grasp.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Map;

import org.junit.jupiter.api.Test;

class StepImportConfigTest {

    @Test
    void defaultsAreTheCheckoutsFolderItsVenvAndAWorkerStartedAtStartUp() {
        StepImportConfig c = StepImportConfig.from(name -> null);
        assertEquals(Path.of("step-import").toAbsolutePath().normalize(), c.directory());
        assertTrue(c.python().startsWith(c.directory().resolve(".venv")), c.python().toString());
        assertEquals(StepImportConfig.Mode.ON, c.mode());
    }

    @Test
    void environmentOverridesAndAnUnknownModeIsRefused() {
        Map<String, String> env = Map.of("STEP_IMPORT_DIR", "/opt/step-import", "STEP_IMPORT_PYTHON", "/usr/bin/python3",
                "STEP_IMPORT", "Lazy");
        StepImportConfig c = StepImportConfig.from(env::get);
        assertEquals(Path.of("/opt/step-import"), c.directory());
        assertEquals(Path.of("/usr/bin/python3"), c.python());
        assertEquals(StepImportConfig.Mode.LAZY, c.mode());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> StepImportConfig.from(Map.of("STEP_IMPORT", "sometimes")::get));
        assertTrue(e.getMessage().contains("on, lazy or off"), e.getMessage());
    }

    @Test
    void fourFilesWaitByDefaultAndTheQueueIsAWholeNumberOfZeroOrMore() {
        assertEquals(4, StepImportConfig.from(name -> null).queue());
        assertEquals(0, StepImportConfig.from(Map.of("STEP_QUEUE", "0")::get).queue());
        assertEquals(12, StepImportConfig.from(Map.of("STEP_QUEUE", " 12 ")::get).queue());
        for (String bad : new String[] {"-1", "many", "2.5"}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> StepImportConfig.from(Map.of("STEP_QUEUE", bad)::get));
            assertTrue(e.getMessage().contains("STEP_QUEUE"), e.getMessage());
        }
    }
}
