// First step of `npm test`: a clear sentence, not a stack trace, when Chromium is missing.
import { accessSync, constants } from 'node:fs';
import { chromiumPath, missingChromiumMessage } from './chromium-path.mjs';

try {
  accessSync(chromiumPath, constants.X_OK);
} catch {
  console.error(`\n${missingChromiumMessage}\n(looked for ${chromiumPath})\n`);
  process.exit(1);
}
