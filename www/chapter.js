// The chapter page's own script. The pseudo-code boxes follow the Minkowski studios' steppers: the line the stepper
// is on is marked, as Red Blob Games' explanations do (STAR follows whichever studio is in star mode, GJK whichever is
// in GJK mode; each line carries data-line, the marked one aria-current="step"). The worked answers open for printing.

/** The STAR lines a star step is on: the start (2), a Type A slide (4) or a Type B slide (5), with the emit (6). */
function starLines(r) {
  if (!r.current || r.step === 0) return [2];
  return [r.current.kind === 'A' ? 4 : 5, 6];
}

/** The GJK lines an iteration is on: the first point (1), a support step (2, 4), or the answer (3 apart, 5 touching). */
function gjkLines(r) {
  const g = r.gjk;
  if (g.last) return [g.intersecting ? 5 : 3];
  return g.shown <= 1 ? [1, 2] : [2, 4];
}

function mark(box, lines) {
  if (!box) return;
  for (const li of box.querySelectorAll('li')) {
    const on = lines.includes(Number(li.dataset.line));
    li.classList.toggle('cs-algo-now', on);
    if (on) li.setAttribute('aria-current', 'step');
    else li.removeAttribute('aria-current');
  }
}

const star = document.getElementById('algo-star')?.closest('.cs-algo');
const gjk = document.getElementById('algo-gjk')?.closest('.cs-algo');
for (const box of [star, gjk]) box?.querySelectorAll('li').forEach((li, k) => (li.dataset.line = String(k + 1)));
for (const studio of document.querySelectorAll('minkowski-studio')) {
  studio.addEventListener('readout', (e) => {
    const r = e.detail;
    if (r.mode === 'star') mark(star, starLines(r));
    if (r.mode === 'gjk') mark(gjk, gjkLines(r));
  });
}

// Printing: the worked answers print open (a closed <details> prints only its summary), and close again after.
let opened = [];
addEventListener('beforeprint', () => {
  opened = [...document.querySelectorAll('details.cs-answer:not([open])')];
  for (const d of opened) d.open = true;
});
addEventListener('afterprint', () => {
  for (const d of opened) d.open = false;
  opened = [];
});
