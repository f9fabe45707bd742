/**
 * The bench-only page of `npm run bench:page -- --world-worker` (bench/page/worker/main.ts),
 * built by vite like the app (same base, target and Content-Security-Policy), into
 * dist-bench-page/world-worker/ beside the app the benchmark serves.
 */
import { defineConfig } from 'vite';
import { CSP_META } from '../../../src/security/csp.ts';

export default defineConfig({
  root: import.meta.dirname,
  base: './',
  plugins: [
    {
      name: 'mts-csp',
      apply: 'build',
      transformIndexHtml: (html: string) =>
        html.replace('<meta charset="UTF-8" />', `<meta charset="UTF-8" />\n    ${CSP_META}`),
    },
  ],
  build: { target: 'es2022', chunkSizeWarningLimit: 2000 },
});
