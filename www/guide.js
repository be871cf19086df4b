// The author's guide's own script: it shows the live example's events, as an author's script would receive them.
const el = document.getElementById('guide-morph');
const log = document.getElementById('guide-log');
if (el && log) {
  const lines = [];
  const show = (line) => {
    lines.unshift(line);
    log.textContent = lines.slice(0, 6).join('\n');
  };
  el.addEventListener('readout', (e) => {
    const r = e.detail;
    show(`readout: occupied ${r.occupied}, percent ${r.percent.toFixed(2)}, qoComponents ${r.qoComponents}, freeComponents ${r.freeComponents}`);
  });
  el.addEventListener('error', (e) => show(`error: ${e.detail.message}`));
}
