// Runs the Khronos glTF-Validator (npm gltf-validator) on each .glb given and prints its
// report summary; exits 1 when any file has an error or a warning.
//   node validate_gltf.js NODE_MODULES_DIR file.glb...
const path = require('path');
const fs = require('fs');
const validator = require(path.join(process.argv[2], 'gltf-validator'));

async function main() {
  let bad = 0;
  for (const file of process.argv.slice(3)) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
      maxIssues: 50,
      externalResourceFunction: () => Promise.reject(new Error('no external resources')),
    });
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos`);
    for (const m of i.messages)
      if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
    if (i.numErrors > 0 || i.numWarnings > 0) bad = 1;
  }
  process.exit(bad);
}
main().catch((e) => { console.error(e); process.exit(2); });
