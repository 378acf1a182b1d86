// A static file server for scripts/test-web.sh: serves DIR on 127.0.0.1 at a
// port the system picks, and prints that port as the first line of stdout.
//   node tests/web/serve.mjs DIR
// Missing files are 404s (the test fails on any), and nothing outside DIR is
// served.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';

const root = path.resolve(process.argv[2] || '.');
const types = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8', '.json': 'application/json', '.png': 'image/png',
};

const server = http.createServer((req, res) => {
  const url = new URL(req.url, 'http://localhost');
  const file = path.join(root, decodeURIComponent(url.pathname));
  const inside = file === root || file.startsWith(root + path.sep);
  fs.readFile(inside && !file.endsWith(path.sep) ? file : '', (err, body) => {
    if (err) {
      res.writeHead(404, {'content-type': 'text/plain'}).end('not found\n');
      return;
    }
    res.writeHead(200, {
      'content-type': types[path.extname(file)] || 'application/octet-stream',
      'cache-control': 'no-store',
    }).end(body);
  });
});

server.listen(0, '127.0.0.1', () => console.log(server.address().port));
process.on('SIGTERM', () => process.exit(0));
