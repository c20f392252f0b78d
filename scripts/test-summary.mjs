// Last step of `npm test`: one plain closing line per test project, from Vitest's JSON reports
// ("unit: 641 passed, 0 failed"), so a reader of the CI log sees at once what ran.
import { readFileSync } from 'node:fs';

let total = { passed: 0, failed: 0, skipped: 0 };
for (const name of ['unit', 'e2e']) {
  const report = JSON.parse(readFileSync(`test-output/${name}.json`, 'utf8'));
  const passed = report.numPassedTests, failed = report.numFailedTests, skipped = report.numPendingTests + report.numTodoTests;
  console.log(`${name}: ${passed} passed, ${failed} failed${skipped ? `, ${skipped} skipped` : ''}`);
  total = { passed: total.passed + passed, failed: total.failed + failed, skipped: total.skipped + skipped };
}
console.log(`${total.passed} passed, ${total.failed} failed${total.skipped ? `, ${total.skipped} skipped` : ''}`);
