// Renders every <div class="math"> block of the book (docs/src/*.md) and of
// the API docs (src/**/*.rs) with the shipped KaTeX, failing on the first
// LaTeX error, so that a typo in an equation fails CI instead of showing red
// in a browser. Run: node docs/check-math.js
"use strict";
const fs = require("fs");
const path = require("path");
const katex = require("./src/katex/katex.min.js");

const root = path.resolve(__dirname, "..");
function files(dir, ext) {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) return files(p, ext);
    return p.endsWith(ext) ? [p] : [];
  });
}

let count = 0;
let failed = 0;
for (const file of [...files(path.join(root, "docs/src"), ".md"), ...files(path.join(root, "src"), ".rs")]) {
  let text = fs.readFileSync(file, "utf8");
  if (file.endsWith(".rs")) {
    text = text
      .split("\n")
      .map((l) => l.replace(/^\s*\/\/[\/!] ?/, ""))
      .join("\n");
  }
  for (const m of text.matchAll(/<div class="math">([\s\S]*?)<\/div>/g)) {
    count += 1;
    try {
      katex.renderToString(m[1], { displayMode: true, throwOnError: true });
    } catch (e) {
      failed += 1;
      console.error(`${path.relative(root, file)}: ${e.message}`);
    }
  }
}
console.log(`${count} equations typeset, ${failed} failed`);
process.exit(failed > 0 || count === 0 ? 1 : 0);
