import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

const MAP_LIBRARIES = [
  {
    group: ['leaflet', '@googlemaps/*'],
    message: 'Only map/google imports Google Maps code; only map/offline imports Leaflet.',
  },
];

/** An ESLint block that forbids `files` to import from the folders `layers` (relative imports). */
function layerRule(files, layers, message, extraPatterns = []) {
  return {
    files,
    rules: {
      'no-restricted-imports': [
        'error',
        { patterns: [...extraPatterns, { regex: `(^|/)(${layers.join('|')})(/|$)`, message }] },
      ],
    },
  };
}

export default tseslint.config(
  {
    ignores: [
      'dist/',
      'dist-e2e-*/',
      'dist-bench-page/',
      'dist-before/',
      'dist-trace/',
      'node_modules/',
      'test-results/',
      'playwright-report/',
      'public/',
    ],
  },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  {
    // Only map/google imports Google Maps code; only map/offline imports Leaflet.
    files: ['src/**/*.ts'],
    ignores: ['src/map/google/**', 'src/map/offline/**'],
    rules: {
      'no-restricted-imports': ['error', { patterns: MAP_LIBRARIES }],
    },
  },
  // Import direction as DESIGN.md draws it (each block repeats the map-library rule: a later
  // block's rule replaces an earlier one for the same files).
  layerRule(
    ['src/map/*.ts'],
    ['charts', 'ui', 'app', 'input', 'io', 'cli'],
    'map/ draws snapshots: it imports no charts, panels or app code (colours are in style/).',
    MAP_LIBRARIES,
  ),
  layerRule(
    ['src/map/google/**/*.ts', 'src/map/offline/**/*.ts'],
    ['charts', 'ui', 'app', 'input', 'io', 'cli'],
    'map/ draws snapshots: it imports no charts, panels or app code (colours are in style/).',
  ),
  layerRule(
    ['src/charts/**/*.ts'],
    ['map', 'ui', 'app', 'input', 'io', 'cli'],
    'charts/ read snapshots: no map, panels or app code.',
    MAP_LIBRARIES,
  ),
  layerRule(
    ['src/app/**/*.ts'],
    ['ui', 'charts', 'input'],
    'app/ is below the panels and inputs: it takes views as interfaces (types it needs live in app/).',
    MAP_LIBRARIES,
  ),
  layerRule(
    ['src/ui/**/*.ts'],
    ['map', 'charts'],
    'ui/ talks to the map and charts through the app, never directly.',
    MAP_LIBRARIES,
  ),
  layerRule(
    ['src/frame/**/*.ts'],
    ['map', 'ui', 'app', 'input', 'charts', 'io', 'cli', 'sim', 'geo'],
    'frame/ (the per-frame budget every view shares) is a bottom layer: it imports nothing of the app.',
  ),
  layerRule(
    ['src/style/**/*.ts'],
    ['map', 'ui', 'app', 'input', 'charts', 'io', 'cli', 'sim', 'geo'],
    'style/ is the bottom layer: it imports nothing of the app.',
  ),
  {
    // The pure core: no DOM, no map or chart library, no clock (DESIGN.md).
    files: ['src/sim/**/*.ts', 'src/geo/**/*.ts'],
    languageOptions: { globals: {} },
    rules: {
      'no-restricted-imports': [
        'error',
        {
          patterns: [
            {
              group: ['leaflet', 'chart.js', '@googlemaps/*'],
              message: 'sim/ and geo/ are pure: no map or chart library.',
            },
            {
              regex: '(^|/)(map|ui|app|input|charts|io|cli)(/|$)',
              message: 'sim/ and geo/ must not depend on the page, IO or CLI layers.',
            },
          ],
        },
      ],
      'no-restricted-globals': [
        'error',
        'window',
        'document',
        'navigator',
        'localStorage',
        'performance',
        'requestAnimationFrame',
      ],
      'no-restricted-properties': [
        'error',
        { object: 'Date', property: 'now' },
        { object: 'Math', property: 'random' },
      ],
    },
  },
);
