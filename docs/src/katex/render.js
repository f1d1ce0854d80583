// Typesets every <div class="math"> (display) and <span class="math">
// (inline) with the KaTeX shipped beside this file: no network is needed.
// An inline equation takes the punctuation that follows it inside, so that
// the line never breaks between the two (theme/book.css keeps a span on one
// line).
(function () {
  function typeset() {
    if (typeof katex === "undefined") { return; }
    document.querySelectorAll("div.math, span.math").forEach(function (el) {
      if (el.dataset.typeset) { return; }
      katex.render(el.textContent, el, {
        displayMode: el.tagName === "DIV",
        throwOnError: false,
      });
      var next = el.nextSibling;
      if (el.tagName === "SPAN" && next && next.nodeType === Node.TEXT_NODE) {
        var stop = /^[,.;:!?)\]]+/.exec(next.textContent);
        if (stop) {
          next.textContent = next.textContent.slice(stop[0].length);
          el.appendChild(document.createTextNode(stop[0]));
        }
      }
      el.dataset.typeset = "1";
    });
  }
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", typeset);
  } else {
    typeset();
  }
})();
