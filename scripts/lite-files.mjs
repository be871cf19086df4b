// The JupyterLite site's own files (scripts/lite.sh): node scripts/lite-files.mjs PYODIDE_LOCK LITE_DIR
//   static/pyodide/pyodide-lock.json: npm's lock cut to the packages whose wheels are beside it (micropip,
//     packaging), each with the digest of that file (Pyodide's loader checks it; npm's lock names Pyodide's own
//     builds of them, which are on its CDN, not in the npm package);
//   jupyter-lite.json: the kernel installs from the site's pypi/ only (never PyPI);
//   files/lab.ipynb: the example notebook, after a first cell that installs the package from pypi/.
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';

const [lockFile, lite] = process.argv.slice(2);
const pyodide = path.join(lite, 'static/pyodide');

function cutLock() {
  const lock = JSON.parse(fs.readFileSync(lockFile, 'utf8'));
  const packages = {};
  for (const name of ['micropip', 'packaging']) {
    const prefix = `${name}-${lock.packages[name].version}-`;
    const file = fs.readdirSync(pyodide).find((f) => f.startsWith(prefix) && f.endsWith('.whl'));
    if (!file) throw new Error(`${pyodide} has no ${prefix}*.whl: python/requirements-lite.txt must pin ${name}==${lock.packages[name].version}, the version Pyodide's lock names`);
    const sha256 = crypto.createHash('sha256').update(fs.readFileSync(path.join(pyodide, file))).digest('hex');
    packages[name] = { ...lock.packages[name], file_name: file, sha256 };
  }
  fs.writeFileSync(path.join(pyodide, 'pyodide-lock.json'), JSON.stringify({ info: lock.info, packages }, null, 1));
}

function config() {
  const settings = { '@jupyterlite/pyodide-kernel-extension:kernel': { disablePyPIFallback: true } };
  fs.writeFileSync(path.join(lite, 'jupyter-lite.json'),
    JSON.stringify({ 'jupyter-lite-schema-version': 0, 'jupyter-config-data': { litePluginSettings: settings } }, null, 1));
}

function notebook() {
  const nb = JSON.parse(fs.readFileSync('examples/jupyter/lab.ipynb', 'utf8'));
  const install = { cell_type: 'code', execution_count: null, metadata: {}, outputs: [],
    source: ['# In JupyterLite the package comes from this site\'s own pypi/ folder.\n', '%pip install cspace-widgets'] };
  nb.cells.splice(1, 0, install);
  nb.metadata.kernelspec = { name: 'python', display_name: 'Python (Pyodide)', language: 'python' };
  fs.writeFileSync(path.join(lite, 'files/lab.ipynb'), JSON.stringify(nb, null, 1));
}

cutLock();
config();
notebook();
