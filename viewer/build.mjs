// Bundle the page into one classic script (Chrome blocks ES-module imports
// from file:// pages) plus its stylesheet and page template, all in dist/.
// The output is committed; CI rebuilds it and checks that nothing changed.
import { build } from 'esbuild';
import { copyFileSync, mkdirSync } from 'node:fs';

mkdirSync('dist', { recursive: true });
await build({
  entryPoints: ['src/main.js'],
  bundle: true,
  format: 'iife',
  minify: true,
  target: 'es2020',
  legalComments: 'eof',
  charset: 'utf8',
  outfile: 'dist/ics-viewer.js',
  logLevel: 'warning',
});
copyFileSync('src/style.css', 'dist/ics-viewer.css');
copyFileSync('src/index.html', 'dist/index.html');
