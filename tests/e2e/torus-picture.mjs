// The Morph's glued torus as the reader sees it, measured in the page (shared by the Chromium and WebDriver tests):
// the WebGL2 layer (if drawn) under the 2-D canvas, composited at the next animation frame (when the layer draws).
// Returns the count of pixels near the palette's amber, lit in shades from 0.55 to 1, and a hash of the picture.
export async function torusPicture(el) {
  await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
  const over = el.querySelector('.cs-torus');
  const t = document.createElement('canvas');
  [t.width, t.height] = [over.width, over.height];
  const x = t.getContext('2d', { willReadFrequently: true });
  if (el.readout.torus.renderer === 'webgl2') x.drawImage(el.querySelector('.cs-torus-gl'), 0, 0);
  x.drawImage(over, 0, 0);
  const px = x.getImageData(0, 0, t.width, t.height).data;
  const probe = document.createElement('canvas').getContext('2d');
  probe.fillStyle = getComputedStyle(el).getPropertyValue('--cs-amber').trim();
  probe.fillRect(0, 0, 1, 1);
  const [r0, g0, b0] = probe.getImageData(0, 0, 1, 1).data;
  let amber = 0;
  let hash = 0;
  for (let i = 0; i < px.length; i += 4) {
    const s = (px[i] + px[i + 1] + px[i + 2]) / (r0 + g0 + b0);
    if (s > 0.5 && s < 1.05 && Math.abs(px[i] - r0 * s) < 14 && Math.abs(px[i + 1] - g0 * s) < 14 && Math.abs(px[i + 2] - b0 * s) < 14) amber++;
    hash = (hash * 31 + px[i] + 7 * px[i + 1] + 13 * px[i + 2]) >>> 0;
  }
  return { amber, hash };
}
