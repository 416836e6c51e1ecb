import { Page, expect } from '@playwright/test';

/** Waits for the part viewer's first frame with content, and a moment for the frame to settle. */
export async function rendered(page: Page) {
  await expect(page.locator('app-part-viewer .viewer[data-rendered=true]')).toBeVisible();
  await page.waitForTimeout(300);
}
