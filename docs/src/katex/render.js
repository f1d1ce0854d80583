// Typesets every <div class="math"> (display) and <span class="math">
// (inline) with the KaTeX shipped beside this file: no network is needed.
(function () {
  function typeset() {
    if (typeof katex === "undefined") { return; }
    document.querySelectorAll("div.math, span.math").forEach(function (el) {
      if (el.dataset.typeset) { return; }
      katex.render(el.textContent, el, {
        displayMode: el.tagName === "DIV",
        throwOnError: false,
      });
      el.dataset.typeset = "1";
    });
  }
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", typeset);
  } else {
    typeset();
  }
})();
