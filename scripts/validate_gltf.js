#!/usr/bin/env node
// Validates glTF 2.0 files (.glb/.gltf) with the Khronos glTF validator, the npm package
// gltf-validator, installed locally by `npm install --prefix .node gltf-validator` (scripts/setup
// tries it; .node/ is gitignored). Prints one JSON summary line per file.
// Exit code: 0 every file has no error, 1 some file has errors, 3 the validator is not installed.
'use strict';
const fs = require('fs');
const path = require('path');

let validator;
try {
  validator = require(require.resolve('gltf-validator', {
    paths: [path.join(__dirname, '..', '.node', 'node_modules'), __dirname],
  }));
} catch (e) {
  console.error('validate_gltf: gltf-validator is not installed (npm install --prefix .node gltf-validator)');
  process.exit(3);
}

async function validate(file) {
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  });
  const issues = report.issues;
  console.log(JSON.stringify({
    path: file,
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    messages: issues.messages.map((m) => `${m.severity === 0 ? 'error' : m.severity === 1 ? 'warning' : 'info'} ${m.code} ${m.pointer || ''}: ${m.message}`),
  }));
  return issues.numErrors === 0;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: validate_gltf.js FILE.glb...');
    process.exit(2);
  }
  let ok = true;
  for (const f of files) ok = (await validate(f)) && ok;
  process.exit(ok ? 0 : 1);
})().catch((e) => {
  console.error('validate_gltf: ' + e);
  process.exit(1);
});
