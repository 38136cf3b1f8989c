#!/usr/bin/env node
// Runs an ONNX model in ONNX Runtime (CPU) and prints its outputs, as an independent check of
// RoboDojo's exported models.
//   node run_model.js MODEL.onnx INPUTS.json
// INPUTS.json: {"obs": {"dims": [N, D], "data": [...]}, ...} (float32 tensors, row-major).
// Prints one JSON object: {"outputs": {name: {"dims": [...], "data": [...]}}, "metadata": {...}}.
'use strict';
const fs = require('fs');
const path = require('path');

// The runtime lives next to this script (npm install --ignore-scripts, see package.json).
let ort;
try {
  ort = require(path.join(__dirname, 'node_modules', 'onnxruntime-node'));
} catch (e) {
  process.stderr.write('run_model.js: onnxruntime-node is not installed (bash scripts/install-deps.sh --onnx)\n');
  process.exit(3);
}

async function main() {
  const [modelPath, inputsPath] = process.argv.slice(2);
  if (!modelPath || !inputsPath) {
    process.stderr.write('usage: node run_model.js MODEL.onnx INPUTS.json\n');
    process.exit(2);
  }
  // Feeds from the JSON file, one float32 tensor per input name.
  const spec = JSON.parse(fs.readFileSync(inputsPath, 'utf8'));
  const feeds = {};
  for (const [name, t] of Object.entries(spec)) feeds[name] = new ort.Tensor('float32', Float32Array.from(t.data), t.dims);
  // One CPU session, then every output as plain numbers (float32 values are exact as doubles).
  const session = await ort.InferenceSession.create(modelPath, {executionProviders: ['cpu']});
  const results = await session.run(feeds);
  const outputs = {};
  for (const name of session.outputNames) {
    const t = results[name];
    outputs[name] = {dims: Array.from(t.dims, Number), data: Array.from(t.data, Number)};
  }
  process.stdout.write(JSON.stringify({inputs: session.inputNames, outputs}) + '\n');
}

main().catch((e) => {
  process.stderr.write('run_model.js: ' + e.message + '\n');
  process.exit(1);
});
