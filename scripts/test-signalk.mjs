#!/usr/bin/env node
// Integration test against a real Signal K server (tests/integration/signalk/signalk.test.ts).
// signalk-server (~270 MB) is installed only for this test, in its own folder with its own
// lockfile, and only when missing: `npm ci` there. Bounded: install ≤ 5 min, test ≤ 3 min.
// Exit code 0 when the test passed. scripts/test-all.mjs runs it as one check, and runs it with
// --install-only first, beside the other checks, so the install does not hold up the suite.
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';

const dir = 'tests/integration/signalk';
const npm = process.platform === 'win32' ? 'npm.cmd' : 'npm';

if (!existsSync(`${dir}/node_modules/signalk-server/bin/signalk-server`)) {
  console.log(`=== installing signalk-server into ${dir} (npm ci, first run only)`);
  const r = spawnSync(npm, ['ci', '--no-audit', '--no-fund', '--prefix', dir], {
    stdio: 'inherit',
    timeout: 5 * 60_000,
  });
  if (r.status !== 0) {
    console.error(
      `test-signalk: could not install signalk-server in ${dir} ` +
        `(npm ci ${r.error ? r.error.message : `exit ${r.status}`})`,
    );
    process.exit(1);
  }
}

if (process.argv[2] === '--install-only') process.exit(0);

const r = spawnSync(
  'npx',
  ['vitest', 'run', '--config', 'tests/integration/vitest.config.ts', ...process.argv.slice(2)],
  { stdio: 'inherit', timeout: 3 * 60_000 },
);
if (r.error) console.error(`test-signalk: ${r.error.message}`);
process.exit(r.status ?? 1);
