// The GLB `ramus param` writes, checked by the Khronos glTF-Validator (npm `gltf-validator`, a
// real client: tools/install-deps.sh installs it under .clients/): 0 errors and 0 warnings, for
// a generated open tube with G, U and the feature flags (TEXCOORD_0 and the custom _U,
// _GEODESIC, _FEATURE attributes). Usage: node gltf_validator_test.js RAMUS_BINARY. Exits 77
// (ctest: skipped) with a message when node's module is absent, 1 on a failed check.
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const { execFileSync } = require('child_process');

let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.log(`gltf_validator_test: skipped: gltf-validator is not installed (${e.code})`);
  process.exit(77);
}

const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'ramus-gltf-'));
const obj = path.join(dir, 'tube.obj');
let text = '';
const n = 16, m = 12;
for (let j = 0; j <= m; ++j) {
  for (let i = 0; i < n; ++i) {
    const a = (2 * Math.PI * i) / n;
    text += `v ${Math.cos(a)} ${Math.sin(a)} ${(4 * j) / m}\n`;
  }
}
for (let j = 0; j < m; ++j) {
  for (let i = 0; i < n; ++i) {
    const a = j * n + i + 1, b = j * n + ((i + 1) % n) + 1;
    text += `f ${a} ${b} ${b + n}\nf ${a} ${b + n} ${a + n}\n`;
  }
}
fs.writeFileSync(obj, text);
const glb = path.join(dir, 'tube.glb');
execFileSync(process.argv[2], ['param', obj, '--root', '0', '--out', glb], { stdio: 'inherit' });
validator.validateBytes(new Uint8Array(fs.readFileSync(glb))).then(
  (report) => {
    const issues = report.issues;
    for (const msg of issues.messages) {
      console.log(`${msg.severity} ${msg.code} ${msg.pointer || ''}: ${msg.message}`);
    }
    console.log(`gltf_validator_test: ${issues.numErrors} errors, ${issues.numWarnings} warnings ` +
                `(validator ${report.validatorVersion})`);
    fs.rmSync(dir, { recursive: true, force: true });
    process.exit(issues.numErrors === 0 && issues.numWarnings === 0 ? 0 : 1);
  },
  (error) => {
    console.log(`gltf_validator_test: the validator failed: ${error}`);
    process.exit(1);
  });
