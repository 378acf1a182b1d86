// node validate.mjs FILE.glb|FILE.gltf ...: Khronos' glTF-Validator on each
// file; prints one JSON line per file (errors, warnings, infos, and every
// error and warning message) and exits 1 when any file has an error.
import fs from 'fs';
import path from 'path';
import validator from 'gltf-validator';

let failed = false;
for (const file of process.argv.slice(2)) {
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: file,
    maxIssues: 0,
    // A .gltf's .bin and images, beside it.
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
      fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)),
                  (err, data) => (err ? reject(err.toString()) : resolve(new Uint8Array(data))));
    }),
  });
  const issues = report.issues;
  const messages = issues.messages.filter((m) => m.severity <= 1)
      .map((m) => `${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  console.log(JSON.stringify({file, errors: issues.numErrors, warnings: issues.numWarnings, infos: issues.numInfos,
                              hints: issues.numHints, messages}));
  if (issues.numErrors > 0) failed = true;
}
process.exit(failed ? 1 : 0);
