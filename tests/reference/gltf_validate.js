#!/usr/bin/env node
// Runs the Khronos glTF validator (npm `gltf-validator`) on one .gltf or .glb file.
// Usage: node gltf_validate.js FILE
// Prints one JSON line: {"errors": n, "warnings": n, "infos": n, "messages": [first 20 issues]}
// and exits 0 when the file has no errors, 1 when it has, 2 when it cannot be read.
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require(path.join(__dirname, 'node_modules', 'gltf-validator'));

const file = process.argv[2];
if (!file) {
    process.stderr.write('usage: gltf_validate.js FILE\n');
    process.exit(2);
}
let data;
try {
    data = new Uint8Array(fs.readFileSync(file));
} catch (e) {
    process.stderr.write(`cannot read ${file}: ${e.message}\n`);
    process.exit(2);
}
const dir = path.dirname(file);
validator
    .validateBytes(data, {
        uri: path.basename(file),
        maxIssues: 100,
        externalResourceFunction: (uri) =>
            new Promise((resolve, reject) => {
                fs.readFile(path.join(dir, decodeURIComponent(uri)), (err, bytes) =>
                    err ? reject(err.toString()) : resolve(new Uint8Array(bytes)));
            }),
    })
    .then((report) => {
        const issues = report.issues;
        process.stdout.write(JSON.stringify({
            errors: issues.numErrors,
            warnings: issues.numWarnings,
            infos: issues.numInfos,
            messages: issues.messages.slice(0, 20).map(
                (m) => `${m.severity === 0 ? 'error' : m.severity === 1 ? 'warning' : 'info'} ${m.code} ${m.pointer || ''}: ${m.message}`),
        }) + '\n');
        process.exit(issues.numErrors === 0 ? 0 : 1);
    })
    .catch((e) => {
        process.stderr.write(`validator failed: ${e}\n`);
        process.exit(2);
    });
