// Validates a .glb or .gltf with the Khronos glTF validator and prints its
// report's summary; exits 1 when the validator reports any error.
// Usage: node validate.mjs FILE
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const file = process.argv[2];
if (!file) {
  console.error('usage: node validate.mjs FILE.glb');
  process.exit(2);
}
const data = new Uint8Array(await readFile(file));
const report = await validator.validateBytes(data, {
  uri: path.basename(file),
  maxIssues: 100,
  externalResourceFunction: (uri) => readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
});
const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
for (const m of messages) {
  if (m.severity <= 1) console.log(`${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer ?? ''}: ${m.message}`);
}
const info = report.info ?? {};
console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos, ${numHints} hints; ` +
  `${info.animationCount ?? 0} animations, ${info.hasSkins ? 'skinned' : 'no skins'} (up to ${info.maxInfluences ?? 0} influences), ` +
  `${info.totalVertexCount ?? 0} vertices, ${info.totalTriangleCount ?? 0} triangles`);
process.exit(numErrors > 0 ? 1 : 0);
