// How every widget writes a number in words: the minus sign (U+2212), never "−0", units and per cent signs held to
// their number by a no-break space, plurals that agree, and shares too small to print said as "< 0.1 %".

const NBSP = '\u00a0';

/** x with `digits` decimals, a true minus sign, and no "−0" for values that round to zero; "—" for none. */
export function fmt(x, digits = 2) {
  if (x == null || Number.isNaN(Number(x))) return '—';
  if (!Number.isFinite(Number(x))) return Number(x) > 0 ? '∞' : '−∞';
  // Any digits an author writes (NaN, 200, −1) are held to what toFixed takes: 0 to 20.
  const d = Number.isFinite(Number(digits)) ? Math.min(20, Math.max(0, Math.round(Number(digits)))) : 2;
  const s = Number(x).toFixed(d);
  return (/^-0(\.0+)?$/.test(s) ? s.slice(1) : s).replace('-', '−');
}

// One formatter for every count (toLocaleString builds a new one per call: a fifth of a millisecond per readout).
const GROUPED = new Intl.NumberFormat('en');

/** An integer with thousands separators and a true minus sign: "9,004", "−6". */
export function count(n) {
  const s = GROUPED.format(Math.abs(Number(n)));
  return Number(n) < 0 ? `−${s}` : s;
}

/** "1 cell", "2,015 cells". */
export const plural = (n, one, many = `${one}s`) => `${count(n)}${NBSP}${n === 1 ? one : many}`;

/** A percentage that never prints a positive share as 0: "33.52 %", "< 0.01 %", "0 %". */
export function pct(x, digits = 2) {
  const least = 10 ** -digits;
  if (x > 0 && x < least / 2) return `<${NBSP}${least.toFixed(digits)}${NBSP}%`;
  return `${fmt(x, digits)}${NBSP}%`;
}

/** Metres, degrees: the unit held to its number. */
export const metres = (x, d = 2) => `${fmt(x, d)}${NBSP}m`;
export const deg = (x, d = 0) => `${fmt(x, d)}°`;
export const pair = (v, d = 2) => `(${fmt(v[0], d)}, ${fmt(v[1], d)})`;

/** The arm's pose in words from θ2 in degrees and the elbow flag: straight (θ2 = 0) and folded (θ2 = ±180°) arms
 * have no elbow side. */
export function elbowWords(theta2Deg, elbowUp) {
  const t = Math.abs(((((theta2Deg + 180) % 360) + 360) % 360) - 180);
  if (t < 1e-9) return 'arm straight';
  if (t > 180 - 1e-9) return 'arm folded';
  return `elbow ${elbowUp ? 'up' : 'down'}`;
}
