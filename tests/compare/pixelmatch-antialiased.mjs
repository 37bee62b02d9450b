// Prints "x y" (from the top left) for each pixel pixelmatch flags as
// anti-aliasing between two PNG files, rows in order: what
// `versor_comparison_pairs antialiased A B` must print.
//   node pixelmatch-antialiased.mjs NODE_MODULES A.png B.png
// threshold 0 makes every pixel whose stored bytes differ a candidate, as
// versor's own listing takes them; pixelmatch draws the ones its rule
// forgives in aaColor, which no other pixel of its output can have (the
// rest are grey or diffColor).
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [modules, fileA, fileB] = process.argv.slice(2);
const load = async (name) => import(pathToFileURL(path.join(modules, name, JSON.parse(
    fs.readFileSync(path.join(modules, name, 'package.json'), 'utf8')).main ?? 'index.js')).href);
const pixelmatch = (await load('pixelmatch')).default;
const { PNG } = await load('pngjs');

const a = PNG.sync.read(fs.readFileSync(fileA));
const b = PNG.sync.read(fs.readFileSync(fileB));
if (a.width !== b.width || a.height !== b.height) throw new Error('the images are not comparable');
const out = new Uint8Array(a.width * a.height * 4);
pixelmatch(a.data, b.data, out, a.width, a.height,
           { threshold: 0, includeAA: false, aaColor: [0, 255, 0], diffColor: [255, 0, 255] });
const lines = [];
for (let y = 0; y < a.height; y++)
    for (let x = 0; x < a.width; x++) {
        const i = (y * a.width + x) * 4;
        if (out[i] === 0 && out[i + 1] === 255 && out[i + 2] === 0) lines.push(`${x} ${y}\n`);
    }
process.stdout.write(lines.join(''));
