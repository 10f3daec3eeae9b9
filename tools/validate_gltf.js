#!/usr/bin/env node
// Runs the Khronos glTF validator on each file given; prints a line per file and
// exits 1 when any file has errors (warnings are printed, not fatal).
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require(path.join(__dirname, 'node_modules', 'gltf-validator'));

(async () => {
  let bad = 0;
  for (const f of process.argv.slice(2)) {
    const data = new Uint8Array(fs.readFileSync(f));
    const r = await validator.validateBytes(data, {
      uri: path.basename(f),
      externalResourceFunction: (uri) =>
        new Promise((ok, fail) => fs.readFile(path.join(path.dirname(f), decodeURIComponent(uri)),
                                              (e, d) => (e ? fail(e) : ok(new Uint8Array(d))))),
    });
    const i = r.issues;
    console.log(`${f}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos`);
    for (const m of i.messages.filter((m) => m.severity <= 1).slice(0, 10))
      console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code}: ${m.message} ${m.pointer || ''}`);
    if (i.numErrors > 0) bad++;
  }
  process.exit(bad ? 1 : 0);
})().catch((e) => { console.error(e); process.exit(2); });
