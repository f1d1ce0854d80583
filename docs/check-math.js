// Renders every <div class="math"> (display) and <span class="math"> (inline)
// of the book (docs/src/*.md) and every display of the API docs
// (src/**/*.rs) with the shipped KaTeX, failing on any LaTeX error, so that a
// typo in an equation fails CI instead of showing red in a browser. An inline
// span is markdown to mdBook, which would eat a `\,` or curl a `'`: so each
// chapter's spans are also read back from the built page (docs/book, made by
// docs/build.sh) and must be the LaTeX that was written. Run after
// docs/build.sh: node docs/check-math.js
"use strict";
const fs = require("fs");
const path = require("path");
const katex = require("./src/katex/katex.min.js");

const root = path.resolve(__dirname, "..");
// Where docs/build.sh puts the book; BOOK_DIR to read another build.
const book = process.env.BOOK_DIR ? path.resolve(process.env.BOOK_DIR) : path.join(root, "docs/book");
function files(dir, ext) {
  return fs.readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) return files(p, ext);
    return p.endsWith(ext) ? [p] : [];
  });
}
function unescapeHtml(s) {
  return s
    .replace(/&lt;/g, "<")
    .replace(/&gt;/g, ">")
    .replace(/&quot;/g, '"')
    .replace(/&#39;/g, "'")
    .replace(/&#x27;/g, "'")
    .replace(/&amp;/g, "&");
}
function spans(text) {
  return [...text.matchAll(/<span class="math">([\s\S]*?)<\/span>/g)].map((m) => m[1]);
}

let displays = 0;
let inline = 0;
let failed = 0;
function typeset(file, tex, displayMode) {
  try {
    katex.renderToString(tex, { displayMode, throwOnError: true });
  } catch (e) {
    failed += 1;
    console.error(`${path.relative(root, file)}: ${e.message}`);
  }
}
for (const file of [...files(path.join(root, "docs/src"), ".md"), ...files(path.join(root, "src"), ".rs")]) {
  let text = fs.readFileSync(file, "utf8");
  if (file.endsWith(".rs")) {
    text = text
      .split("\n")
      .map((l) => l.replace(/^\s*\/\/[\/!] ?/, ""))
      .join("\n");
  }
  for (const m of text.matchAll(/<div class="math">([\s\S]*?)<\/div>/g)) {
    displays += 1;
    typeset(file, m[1], true);
  }
  if (!file.endsWith(".md")) continue;
  // Code blocks are Rust, not prose: a span inside one is text.
  const written = spans(text.replace(/^```[\s\S]*?^```/gm, ""));
  for (const tex of written) {
    inline += 1;
    typeset(file, tex, false);
  }
  const page = path.join(book, path.basename(file, ".md") + ".html");
  if (written.length === 0 || path.basename(file) === "SUMMARY.md") continue;
  if (!fs.existsSync(page)) {
    failed += 1;
    console.error(`${path.relative(root, page)}: not built (run docs/build.sh first)`);
    continue;
  }
  const built = spans(fs.readFileSync(page, "utf8")).map(unescapeHtml);
  const changed = written.findIndex((tex, i) => built[i] !== tex);
  if (built.length !== written.length || changed >= 0) {
    failed += 1;
    const i = changed >= 0 ? changed : written.length;
    console.error(
      `${path.relative(root, file)}: ${written.length} inline spans written, ${built.length} built; ` +
        `first changed by markdown: ${JSON.stringify(written[i])} became ${JSON.stringify(built[i])} ` +
        "(an _ after } or ) can pair with another into emphasis: write a space before it, `} _{r}`)",
    );
  }
}
console.log(`${displays} displays and ${inline} inline spans typeset, ${failed} failed`);
process.exit(failed > 0 || displays === 0 ? 1 : 0);
