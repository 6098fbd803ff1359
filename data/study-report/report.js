// The study report's own code, inlined into index.html after the Vega scripts: sortable tables, the charts
// (vegaEmbed on each chart's div) and a status record in the DOM that a headless browser reads back.
(function () {
  "use strict";

  const errors = [];
  window.addEventListener("error", function (event) {
    errors.push(String(event.message || event.error || "error"));
  });
  window.addEventListener("unhandledrejection", function (event) {
    errors.push("unhandled rejection: " + String(event.reason));
  });

  // Sorting: a click on a header sorts the body rows by that column, numbers as numbers, text in the user's
  // collation; a second click reverses. Missing values (empty data-value) stay last either way.
  function sortKey(cell, numeric) {
    const raw = cell.hasAttribute("data-value") ? cell.getAttribute("data-value") : cell.textContent.trim();
    if (raw === "") return null;
    if (!numeric) return raw;
    const value = Number(raw);
    return Number.isFinite(value) ? value : null;
  }

  function sortTable(table, column, header) {
    const numeric = header.dataset.type === "number";
    const ascending = header.getAttribute("aria-sort") !== "ascending";
    for (const other of table.tHead.rows[0].cells) other.removeAttribute("aria-sort");
    header.setAttribute("aria-sort", ascending ? "ascending" : "descending");
    const body = table.tBodies[0];
    const rows = Array.from(body.rows).map(function (row, index) {
      return { row: row, index: index, key: sortKey(row.cells[column], numeric) };
    });
    const collator = new Intl.Collator(undefined, { numeric: true, sensitivity: "base" });
    rows.sort(function (a, b) {
      if (a.key === null || b.key === null) {
        if (a.key === b.key) return a.index - b.index;
        return a.key === null ? 1 : -1;
      }
      const order = numeric ? a.key - b.key : collator.compare(a.key, b.key);
      return (ascending ? order : -order) || a.index - b.index;
    });
    for (const entry of rows) body.appendChild(entry.row);
  }

  function makeSortable(table) {
    const headers = table.tHead.rows[0].cells;
    for (let column = 0; column < headers.length; ++column) {
      const header = headers[column];
      if (header.classList.contains("nosort")) continue;
      header.addEventListener("click", function () {
        sortTable(table, column, header);
      });
    }
  }

  // Wide tables scroll sideways inside their section rather than widening the page.
  function wrapForScrolling(table) {
    const wrapper = document.createElement("div");
    wrapper.className = "table-scroll";
    table.parentNode.insertBefore(wrapper, table);
    wrapper.appendChild(table);
  }

  for (const table of document.querySelectorAll("table.sortable")) {
    makeSortable(table);
    wrapForScrolling(table);
  }

  // Charts: each spec names the dataset it reads; it gets only that one. The curves come as one entry per
  // curve with arrays of samples (a third of the size of one object per sample) and are expanded here.
  function expandCurves(series) {
    const rows = [];
    for (const curve of series) {
      for (let i = 0; i < curve.t.length; ++i) {
        rows.push({ input: curve.input, method: curve.method, key: curve.key, t: curve.t[i], value: curve.value[i] });
      }
    }
    return rows;
  }

  function rectOf(element) {
    const box = element.getBoundingClientRect();
    return {
      x: Math.round(box.left + window.scrollX),
      y: Math.round(box.top + window.scrollY),
      width: Math.round(box.width),
      height: Math.round(box.height),
    };
  }

  function embedChart(chart, datasets) {
    const element = document.getElementById(chart.id);
    const spec = chart.spec;
    const name = spec.data && spec.data.name;
    spec.datasets = {};
    spec.datasets[name] = datasets[name] || [];
    return vegaEmbed(element, spec, { actions: false, renderer: "canvas" }).then(function () {
      return { id: chart.id, ok: true };
    });
  }

  function record(outcomes, expected) {
    let rendered = 0;
    const charts = outcomes.map(function (outcome, index) {
      const id = expected[index].id;
      const element = document.getElementById(id);
      if (outcome.status === "fulfilled") {
        ++rendered;
        return { id: id, ok: true, rect: rectOf(element) };
      }
      const message = String((outcome.reason && outcome.reason.message) || outcome.reason);
      errors.push(id + ": " + message);
      element.classList.add("chart-failed");
      element.textContent = "This chart could not be drawn: " + message;
      return { id: id, ok: false, error: message, rect: rectOf(element) };
    });
    const page = document.documentElement;
    const status = {
      expected: expected.length,
      rendered: rendered,
      errors: errors,
      charts: charts,
      page: { width: page.scrollWidth, height: page.scrollHeight },
    };
    document.getElementById("report-status").textContent = JSON.stringify(status);
    document.body.dataset.chartsExpected = String(expected.length);
    document.body.dataset.chartsRendered = String(rendered);
    document.body.dataset.errors = String(errors.length);
    document.body.dataset.reportReady = "true";
  }

  const payload = JSON.parse(document.getElementById("report-charts").textContent);
  payload.datasets.curves = expandCurves(payload.datasets.curves);
  const charts = payload.charts;
  const embeds = typeof vegaEmbed === "function"
    ? charts.map(function (chart) {
        try {
          return embedChart(chart, payload.datasets);
        } catch (error) {
          return Promise.reject(error);
        }
      })
    : charts.map(function () {
        return Promise.reject(new Error("vegaEmbed is not loaded"));
      });
  Promise.allSettled(embeds).then(function (outcomes) {
    record(outcomes, charts);
  });
})();
