// Validates glTF files with the Khronos glTF-Validator and exits non-zero when any file has an error.
// Usage: node scripts/validate-gltf.mjs VALIDATOR_PACKAGE_DIR FILE...
// Prints one summary line per file, and every error and warning message.
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';

const [validatorDir, ...files] = process.argv.slice(2);
if (!validatorDir || files.length === 0) {
  console.error('usage: validate-gltf.mjs VALIDATOR_PACKAGE_DIR FILE...');
  process.exit(2);
}
const validator = createRequire(import.meta.url)(path.resolve(validatorDir));

let failed = false;
for (const file of files) {
  const bytes = new Uint8Array(await readFile(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
  });
  const { numErrors, numWarnings, numInfos } = report.issues;
  console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos`);
  for (const message of report.issues.messages) {
    if (message.severity <= 1) console.log(`  ${message.severity === 0 ? 'error' : 'warning'} ${message.code} at ${message.pointer ?? '-'}: ${message.message}`);
  }
  if (numErrors > 0) failed = true;
}
process.exit(failed ? 1 : 0);
