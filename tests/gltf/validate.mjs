// Runs the Khronos glTF validator (npm's gltf-validator) on each file given,
// prints its errors and warnings, and exits 1 when any file has an error.
//   node validate.mjs VALIDATOR_DIR FILE...
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';

const [validatorDir, ...files] = process.argv.slice(2);
const validator = createRequire(path.join(validatorDir, 'package.json'))('gltf-validator');
let failed = false;
for (const file of files) {
  const report = await validator.validateBytes(new Uint8Array(await readFile(file)), { uri: path.basename(file), maxIssues: 200 });
  const { numErrors, numWarnings } = report.issues;
  console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings (gltf-validator ${report.validatorVersion})`);
  for (const m of report.issues.messages)
    if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer ?? '/'}: ${m.message}`);
  failed ||= numErrors > 0;
}
process.exit(failed ? 1 : 0);
