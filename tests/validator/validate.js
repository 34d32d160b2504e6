#!/usr/bin/env node
// Runs the Khronos glTF validator on one .glb/.gltf file and prints its summary and issues.
// Exit 0: no errors and no warnings (infos and hints, e.g. UNSUPPORTED_EXTENSION for MSFT_lod,
// are printed but allowed). Exit 1: any error or warning. Exit 2: usage, unreadable file, or a
// file the validator cannot parse at all.
// Warnings fail too because everything we validate is written by our own tools: a warning
// (e.g. a skinned mesh node with a transform) is a bug in the writer, not in someone's asset.
'use strict';

const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

async function main(argv) {
  if (argv.length !== 1) {
    console.error('usage: node validate.js FILE.glb|FILE.gltf');
    return 2;
  }
  const file = argv[0];
  let bytes;
  try {
    bytes = fs.readFileSync(file);
  } catch (e) {
    console.error(`error: ${file}: ${e.message}`);
    return 2;
  }
  const dir = path.dirname(path.resolve(file));
  const report = await validator.validateBytes(new Uint8Array(bytes), {
    uri: path.basename(file),
    maxIssues: 200,
    // External buffers/images are resolved next to the file and may not leave its folder.
    externalResourceFunction: (uri) => new Promise((resolve, reject) => {
      const full = path.resolve(dir, decodeURIComponent(uri));
      if (path.relative(dir, full).startsWith('..')) return reject(`${uri}: outside ${dir}`);
      fs.readFile(full, (err, data) => (err ? reject(err.toString()) : resolve(data)));
    }),
  });
  const s = report.issues;
  console.log(`${file}: ${s.numErrors} errors, ${s.numWarnings} warnings, ${s.numInfos} infos, ` +
              `${s.numHints} hints (validator ${report.validatorVersion})`);
  const severities = ['error', 'warning', 'info', 'hint'];
  for (const m of s.messages) {
    console.log(`  ${severities[m.severity] || m.severity}: ${m.code} at ${m.pointer || '-'}: ` +
                m.message);
  }
  return s.numErrors > 0 || s.numWarnings > 0 ? 1 : 0;
}

main(process.argv.slice(2)).then(
    (code) => process.exit(code),
    (e) => {
      console.error(`error: ${process.argv[2]}: validator failed: ${e}`);
      process.exit(2);
    });
