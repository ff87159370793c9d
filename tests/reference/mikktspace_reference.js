#!/usr/bin/env node
// Runs the MikkTSpace reference (npm `mikktspace`, a WebAssembly build of the reference
// implementation via gltf-rs/mikktspace) on a batch of unindexed triangle meshes.
//
// Usage: node mikktspace_reference.js IN.bin OUT.bin
//   IN:  uint32 meshCount, then per mesh: uint32 cornerCount (a multiple of 3), float32
//        positions[3·n], normals[3·n], uvs[2·n] (little-endian, one entry per corner).
//   OUT: per mesh float32 tangents[4·n] (xyz, w = ±1), as generateTangents returns them.
// Prints one JSON line on stdout: {"meshes": count, "seconds": [time in generateTangents per mesh]}.
'use strict';
const fs = require('fs');
const path = require('path');
const { generateTangents } = require(path.join(__dirname, 'node_modules', 'mikktspace'));

const [inPath, outPath] = process.argv.slice(2);
if (!inPath || !outPath) {
    process.stderr.write('usage: mikktspace_reference.js IN.bin OUT.bin\n');
    process.exit(2);
}
const input = fs.readFileSync(inPath);
const bytes = new Uint8Array(input.buffer, input.byteOffset, input.byteLength);
let offset = 0;
function u32() {
    const v = input.readUInt32LE(offset);
    offset += 4;
    return v;
}
function f32(count) {
    // Copy into an aligned Float32Array.
    const out = new Float32Array(count);
    new Uint8Array(out.buffer).set(bytes.subarray(offset, offset + 4 * count));
    offset += 4 * count;
    return out;
}
const meshCount = u32();
const outputs = [];
const seconds = [];
for (let m = 0; m < meshCount; ++m) {
    const n = u32();
    const positions = f32(3 * n), normals = f32(3 * n), uvs = f32(2 * n);
    const start = process.hrtime.bigint();
    const tangents = generateTangents(positions, normals, uvs);
    seconds.push(Number(process.hrtime.bigint() - start) / 1e9);
    if (tangents.length !== 4 * n) {
        process.stderr.write(`mesh ${m}: expected ${4 * n} floats, got ${tangents.length}\n`);
        process.exit(1);
    }
    outputs.push(Buffer.from(tangents.buffer, tangents.byteOffset, tangents.byteLength));
}
fs.writeFileSync(outPath, Buffer.concat(outputs));
process.stdout.write(JSON.stringify({ meshes: meshCount, seconds }) + '\n');
