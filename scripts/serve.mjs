// `node scripts/serve.mjs DIR [--port N] [--no-csp]`: serves DIR on 127.0.0.1 with the strict Content-Security-Policy
// the widgets promise to work under (--no-csp leaves it off; --csp is accepted and is the default). Prints the URL.
import { createStaticServer } from './static-server.mjs';

const args = process.argv.slice(2);
const portArg = args.indexOf('--port');
const root = args.find((a, i) => !a.startsWith('--') && (portArg < 0 || i !== portArg + 1)) || 'dist';
const port = Number(portArg >= 0 ? args[portArg + 1] : process.env.PORT || 8080);
const csp = !args.includes('--no-csp');
const server = createStaticServer(root, { csp });
server.listen(port, '127.0.0.1', () => {
  console.log(`serving ${root} at http://127.0.0.1:${server.address().port}/${csp ? ' (with CSP)' : ' (no CSP)'}`);
});
