import { expect, test } from '@playwright/test';
import {
  field,
  fastForward,
  fill,
  nextFrames,
  openApp,
  readout,
  readoutNumber,
  snapshot,
  waitForSimTime,
} from './page-helpers';

test.describe('the simulator page (offline map)', () => {
  test('a click on the map sets the start; a click while running changes nothing', async ({ page }) => {
    await openApp(page);
    const map = page.locator('#map');
    const box = (await map.boundingBox())!;
    await map.click({ position: { x: box.width * 0.3, y: box.height * 0.3 } });
    const lat = Number(await field(page, 'Latitude (°)').inputValue());
    const lng = Number(await field(page, 'Longitude (°)').inputValue());
    // Default view is centred on 22.2 N 91.8 E: up-left of the centre is north-west of it.
    expect(lat).toBeGreaterThan(22.2);
    expect(lng).toBeLessThan(91.8);
    expect(Math.abs(lat - 22.2)).toBeLessThan(1);
    await page.getByRole('button', { name: 'Start' }).click();
    await map.click({ position: { x: box.width * 0.8, y: box.height * 0.8 } });
    expect(Number(await field(page, 'Latitude (°)').inputValue())).toBe(lat);
    expect(Number(await field(page, 'Longitude (°)').inputValue())).toBe(lng);
    const s = await snapshot(page);
    expect(s.ships[0].latDeg).toBeCloseTo(lat, 2);
  });

  test('runs at ×10 with a starboard rudder, then reverses to port mid-run', async ({ page }) => {
    await openApp(page);
    await fill(page, 'Latitude (°)', 22.2);
    await fill(page, 'Longitude (°)', 91.8);
    await fill(page, 'K′', 1.4);
    await fill(page, 'T′', 2.9);
    await fill(page, 'Ship length (m)', 320);
    await fill(page, 'Ship breadth (m)', 58);
    await fill(page, 'Ship speed (kn)', 15.5);
    await fill(page, 'Heading (°)', 0);
    await fill(page, 'Rudder velocity (°/s)', 1.76);
    await fill(page, 'Rudder command (°)', 20);
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('10');

    // The rudder ramps at 1.76 °/s toward 20°: between 5 and 10 s it is 1.76·t.
    const early = await waitForSimTime(page, 5);
    expect(early.ships[0].rudderDeg).toBeCloseTo(Math.min(20, 1.76 * early.tS), 6);
    await expect(field(page, 'Ship speed (kn)')).toHaveJSProperty('readOnly', true);

    const s1 = await fastForward(page, 60);
    const own = s1.ships[0];
    expect(own.rudderDeg).toBe(20);
    expect(own.headingDeg).toBeGreaterThan(5);
    expect(own.rotDegPerS).toBeGreaterThan(0);
    expect(own.latDeg).toBeGreaterThan(22.2); // heading north …
    expect(own.lngDeg).toBeGreaterThan(91.8); // … turning to starboard, so east too
    expect(await readoutNumber(page, 'Rate of turn (°/s)')).toBeGreaterThan(0);
    expect(await readoutNumber(page, 'Rate of turn (°/min)')).toBeGreaterThan(0);
    // The readouts are written at most every 100 ms: the latest time shows within that.
    await expect.poll(() => readoutNumber(page, 'Elapsed time (s)')).toBeGreaterThanOrEqual(60);
    await expect(readout(page, 'Heading (°)')).toHaveText(/^\d{3}\.\d$/);
    await expect(readout(page, 'Latitude (°)')).toHaveText(/^22\.\d{6}$/);
    const trail1 = await page.evaluate(() => window.__mts.map().trailVertexCount(0));
    const pts1 = await page.evaluate(() => [
      window.__mts.chartPoints('heading', 0),
      window.__mts.chartPoints('rot', 0),
    ]);
    expect(trail1).toBeGreaterThan(1);
    expect(pts1[0]).toBeGreaterThan(10);
    expect(pts1[1]).toBeGreaterThan(10);

    // Mid-run: the command to port. The rudder swings back at the rudder velocity and the turn reverses.
    await fill(page, 'Rudder command (°)', -20);
    const tCmd = (await snapshot(page)).tS;
    const s2 = await waitForSimTime(page, tCmd + 10);
    expect(s2.ships[0].rudderCommandDeg).toBe(-20);
    expect(s2.ships[0].rudderDeg).toBeLessThan(20 - 1.76 * 9);
    const s3 = await fastForward(page, tCmd + 150);
    expect(s3.ships[0].rudderDeg).toBe(-20);
    expect(s3.ships[0].rotDegPerS).toBeLessThan(0);
    const trail2 = await page.evaluate(() => window.__mts.map().trailVertexCount(0));
    expect(trail2).toBeGreaterThan(trail1);
    const pts2 = await page.evaluate(() => window.__mts.chartPoints('heading', 0));
    expect(pts2).toBeGreaterThan(pts1[0]);

    await page.screenshot({ path: 'test-results/screens/page-running-offline.png' });
    await page.locator('#charts').screenshot({ path: 'test-results/screens/page-graphs.png' });

    // Pause holds time; Resume goes on; Reset clears.
    await page.getByRole('button', { name: 'Pause' }).click();
    const tPaused = (await snapshot(page)).tS;
    await nextFrames(page, 30);
    expect((await snapshot(page)).tS).toBe(tPaused);
    await page.getByRole('button', { name: 'Resume' }).click();
    await waitForSimTime(page, tPaused + 2);
    await page.getByRole('button', { name: 'Reset' }).click();
    await expect(page.getByRole('button', { name: 'Start' })).toBeEnabled();
    await expect(readout(page, 'Heading (°)')).toHaveText('—');
    await expect(field(page, 'Ship speed (kn)')).toHaveJSProperty('readOnly', false);
  });

  for (const c of [
    { name: 'southern hemisphere, heading south', lat: -33.9, lng: 18.4, heading: 180, dLat: -1, dLng: 0 },
    { name: 'western hemisphere, heading west', lat: 40.6, lng: -74.0, heading: 270, dLat: 0, dLng: -1 },
    {
      name: 'south-west quadrant, heading north-east',
      lat: -34.6,
      lng: -58.3,
      heading: 45,
      dLat: 1,
      dLng: 1,
    },
  ]) {
    test(`moves the right way in the ${c.name}`, async ({ page }) => {
      await openApp(page);
      await fill(page, 'Latitude (°)', c.lat);
      await fill(page, 'Longitude (°)', c.lng);
      await fill(page, 'Heading (°)', c.heading);
      await fill(page, 'Rudder command (°)', 0);
      await page.getByRole('button', { name: 'Start' }).click();
      await page.getByLabel('Time acceleration').selectOption('100');
      const s = await waitForSimTime(page, 120);
      const own = s.ships[0];
      if (c.dLat) expect(Math.sign(own.latDeg - c.lat)).toBe(c.dLat);
      else expect(own.latDeg).toBeCloseTo(c.lat, 3);
      if (c.dLng) expect(Math.sign(own.lngDeg - c.lng)).toBe(c.dLng);
      else expect(own.lngDeg).toBeCloseTo(c.lng, 3);
      // distance run = U·t whatever the quadrant
      expect(own.distanceRunM).toBeCloseTo(((15.5 * 1852) / 3600) * s.tS, 0);
    });
  }

  test('runs across the antimeridian', async ({ page }) => {
    await openApp(page);
    await fill(page, 'Latitude (°)', -16.5);
    await fill(page, 'Longitude (°)', 179.995);
    await fill(page, 'Heading (°)', 90);
    await fill(page, 'Rudder command (°)', 0);
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('100');
    // 0.005° of longitude at 16.5° S ≈ 534 m ≈ 67 s at 15.5 kn; at ×100 a frame may jump many
    // seconds, so compare with where the ship must be at the snapshot's own time.
    const s = await waitForSimTime(page, 100);
    await page.getByRole('button', { name: 'Pause' }).click();
    const p = await snapshot(page);
    const runDeg =
      ((((15.5 * 1852) / 3600) * p.tS) / (6378137 * Math.cos((16.5 * Math.PI) / 180))) * (180 / Math.PI);
    expect(s.tS).toBeGreaterThanOrEqual(100);
    expect(p.ships[0].lngDeg).toBeCloseTo(179.995 + runDeg - 360, 4);
    expect(p.ships[0].lngDeg).toBeGreaterThan(-180);
    expect(p.ships[0].latDeg).toBeCloseTo(-16.5, 3);
    await expect(readout(page, 'Longitude (°)')).toHaveText(/^-179\.9\d{5}$/);
    await page.screenshot({ path: 'test-results/screens/page-antimeridian.png' });
  });

  test('every invalid input is named and Start stays disabled', async ({ page }) => {
    await openApp(page);
    const start = page.getByRole('button', { name: 'Start' });
    await expect(start).toBeEnabled();
    const cases: [string, string, RegExp][] = [
      ['Latitude (°)', '95', /at most 89/],
      ['Longitude (°)', 'abc', /not a number/],
      ['K′', '0', /greater than 0/],
      ['T′', '-2', /greater than 0/],
      ['Ship length (m)', '', /enter a number/],
      ['Ship length (m)', '1,000', /thousands separator/],
      ['Ship breadth (m)', '400', /at most 120/],
      ['Ship speed (kn)', '0', /undefined at rest/],
      ['Heading (°)', '400', /at most 360/],
      ['Rudder velocity (°/s)', '0', /at least 0\.01/],
      ['Rudder command (°)', '50', /at most 35/],
    ];
    for (const [label, bad, why] of cases) {
      const input = field(page, label);
      const good = await input.inputValue();
      await input.fill(bad);
      await expect(input).toHaveAttribute('aria-invalid', 'true');
      const errId = await input.getAttribute('aria-describedby');
      // The message names its field by the label, and Start's tooltip says which field and why.
      const message = page.locator(`#${errId}`);
      await expect(message).toHaveText(why);
      expect(await message.textContent()).toMatch(new RegExp(`^${label.replace(/[()′]/g, '\\$&')}: `));
      await expect(start).toBeDisabled();
      await expect(start).toHaveAttribute('title', `Start is disabled: ${await message.textContent()}`);
      await input.fill(good);
      await expect(input).toHaveAttribute('aria-invalid', 'false');
      await expect(start).toBeEnabled();
      await expect(start).toHaveAttribute('title', 'Start the ship from the given position');
    }
    // Cross-field: the file loader's own rule (breadth ≤ 0.6 × length), shown at the breadth field.
    await fill(page, 'Ship length (m)', 50);
    await fill(page, 'Ship breadth (m)', 40);
    const breadth = field(page, 'Ship breadth (m)');
    await expect(breadth).toHaveAttribute('aria-invalid', 'true');
    const breadthMessage = 'Ship breadth (m): must be ≤ 0.6 × the length = 30 m for a ship 50 m long.';
    await expect(page.locator('#error-breadthM')).toHaveText(breadthMessage);
    await expect(start).toBeDisabled();
    await expect(start).toHaveAttribute('title', `Start is disabled: ${breadthMessage}`);
    await fill(page, 'Ship breadth (m)', 30);
    await expect(start).toBeEnabled();
    await fill(page, 'Ship length (m)', 320);
    await fill(page, 'Ship breadth (m)', 58);
    // All at once: still every field marked, nothing started, page alive.
    await field(page, 'Ship speed (kn)').fill('x');
    await field(page, 'K′').fill('-1');
    await expect(start).toBeDisabled();
    await expect(start).toHaveAttribute(
      'title',
      /^Start is disabled: K′: must be greater than 0: .* \(and 1 more field marked\)$/,
    );
    // An action that needs the form says which field too.
    await page.getByRole('button', { name: 'Add ship' }).click();
    await expect(page.locator('#error-banner')).toContainText(
      'Correct the marked fields first: K′: must be greater than 0',
    );
    await page.screenshot({ path: 'test-results/screens/page-invalid-inputs.png' });
    expect(await page.evaluate(() => window.__mts.state())).toBe('idle');
  });

  test('a file the CLI runs is one the form takes: heading −90, rudder rate 1e9, dtS 1 → Start is enabled', async ({
    page,
  }) => {
    await openApp(page);
    const file = {
      version: 1,
      name: 'Edges',
      dtS: 1,
      ships: [
        {
          name: 'Edge',
          model: { type: 'nomoto', kPrime: 1.4, tPrime: 2.9 },
          lengthM: 320,
          breadthM: 58,
          speedKn: 15.5,
          rudder: { rateDegPerS: 1e9, maxDeg: 35 },
          start: { latDeg: 22.2, lngDeg: 91.8, headingDeg: -90 },
          rudderCommands: [{ atS: 0, deg: 10 }],
        },
      ],
    };
    await page.locator('input[type=file]').setInputFiles({
      name: 'edges.json',
      mimeType: 'application/json',
      buffer: Buffer.from(JSON.stringify(file)),
    });
    await expect(page.locator('#notice')).toContainText('Press Start');
    await expect(field(page, 'Heading (°)')).toHaveValue('-90');
    await expect(field(page, 'Rudder velocity (°/s)')).toHaveAttribute('aria-invalid', 'false');
    const start = page.getByRole('button', { name: 'Start' });
    await expect(start).toBeEnabled();
    // The file's step is the form's now: a T′ too short for 1 s is refused, as the file would be.
    await fill(page, 'T′', 0.02);
    await expect(page.locator('#error-tPrime')).toContainText(
      'T′: gives a time constant T = T′·L/U = 0.803 s',
    );
    await expect(start).toBeDisabled();
    await expect(start).toHaveAttribute('title', /^Start is disabled: T′: gives a time constant/);
    await fill(page, 'T′', 2.9);
    await start.click();
    await waitForSimTime(page, 5);
    // −90 is 270: the ship heads west, turning to starboard.
    const s = await snapshot(page);
    expect(s.ships[0].headingDeg).toBeGreaterThan(270);
    expect(s.ships[0].lngDeg).toBeLessThan(91.8);
  });

  test('a reload keeps the inputs and restores the run where it was', async ({ page }) => {
    await openApp(page);
    await fill(page, 'T′', 5.8);
    await fill(page, 'Rudder command (°)', 25);
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('50');
    await waitForSimTime(page, 100);
    await fill(page, 'Rudder command (°)', -10);
    await waitForSimTime(page, 160);
    await page.getByRole('button', { name: 'Pause' }).click();
    const before = await snapshot(page);
    // The session is saved every 2 s: wait until the paused run's checkpoint is written.
    await expect
      .poll(() => page.evaluate(() => window.__mts.sessionSave().writtenStepCount), { timeout: 60_000 })
      .toBe(before.stepCount);
    await page.reload();
    await expect(page.getByRole('status').filter({ hasText: 'Restored your run' })).toBeVisible();
    await expect(field(page, 'T′')).toHaveValue('5.8');
    const after = await snapshot(page);
    expect(after.tS).toBeCloseTo(before.tS, 6);
    expect(after.ships[0].headingDeg).toBeCloseTo(before.ships[0].headingDeg, 6);
    expect(after.ships[0].latDeg).toBeCloseTo(before.ships[0].latDeg, 9);
    await expect(page.getByRole('button', { name: 'Resume' })).toBeEnabled();
  });

  test('two ships with different T′ run side by side', async ({ page }) => {
    await openApp(page);
    await fill(page, 'T′', 2.9);
    await page.getByRole('button', { name: 'Add ship' }).click();
    await fill(page, 'T′', 5.8);
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('50');
    const s = await waitForSimTime(page, 120);
    expect(s.ships.length).toBe(2);
    // The larger T′ builds its turn more slowly.
    expect(s.ships[1].headingDeg).toBeGreaterThan(s.ships[0].headingDeg);
    expect(await page.evaluate(() => window.__mts.chartPoints('heading', 1))).toBeGreaterThan(5);
    await page.screenshot({ path: 'test-results/screens/page-two-ships.png' });

    // Two ships (the added one sails as traffic): a comparison, both charted, whatever is selected.
    expect(await page.evaluate(() => window.__mts.charts.charted())).toEqual([0, 1]);
    await page.evaluate(() => window.__mts.charts.setCharted([1]));
    expect(await page.evaluate(() => window.__mts.charts.charted())).toEqual([0, 1]);

    // Redraws are bounded (each chart ≤ 10 Hz, one chart per frame), whatever the frame rate.
    const { redraws, frames } = await page.evaluate(
      () =>
        new Promise<{ redraws: number; frames: number }>((done) => {
          const r0 = window.__mts.charts.redrawCount;
          const t0 = performance.now();
          let frames = 0;
          const tick = (now: number) => {
            frames++;
            if (now - t0 < 2000) requestAnimationFrame(tick);
            else done({ redraws: window.__mts.charts.redrawCount - r0, frames });
          };
          requestAnimationFrame(tick);
        }),
    );
    expect(redraws).toBeGreaterThan(0);
    expect(redraws).toBeLessThanOrEqual(Math.min(frames + 1, 2 * 2 * 10 + 2));
  });

  test('the charts show the own ships, and a traffic ship only while it is selected', async ({ page }) => {
    await openApp(page);
    const ship = (name: string, role: 'own' | 'traffic', lngDeg: number) => ({
      name,
      role,
      model: { type: 'nomoto', kPrime: 1.4, tPrime: 2.9 },
      lengthM: 200,
      breadthM: 32,
      speedKn: 12,
      rudder: { rateDegPerS: 2.3, maxDeg: 35 },
      start: { latDeg: 20, lngDeg, headingDeg: 0 },
      rudderCommands: [{ atS: 0, deg: 10 }],
    });
    const scenario = {
      version: 1,
      name: 'charted ships',
      ships: [
        ship('Own', 'own', 89.5),
        ship('Traffic A', 'traffic', 89.52),
        ship('Traffic B', 'traffic', 89.54),
      ],
    };
    await page
      .locator('input[type=file]')
      .first()
      .setInputFiles({
        name: 'charted.json',
        mimeType: 'application/json',
        buffer: Buffer.from(JSON.stringify(scenario)),
      });
    await expect(page.locator('#notice')).toContainText('Loaded');
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('10');
    await waitForSimTime(page, 20);
    expect(await page.evaluate(() => window.__mts.charts.charted())).toEqual([0]);
    expect(await page.evaluate(() => window.__mts.chartPoints('heading', 2))).toBe(0);
    await page.evaluate(() => window.__mts.charts.setCharted([2]));
    expect(await page.evaluate(() => window.__mts.charts.charted())).toEqual([0, 2]);
    await expect.poll(() => page.evaluate(() => window.__mts.chartPoints('heading', 2))).toBeGreaterThan(5);
    await page.evaluate(() => window.__mts.charts.setCharted([]));
    expect(await page.evaluate(() => window.__mts.charts.charted())).toEqual([0]);
    await expect.poll(() => page.evaluate(() => window.__mts.chartPoints('heading', 2))).toBe(0);
    expect(await page.evaluate(() => window.__mts.chartPoints('heading', 0))).toBeGreaterThan(5);
  });

  test('applying map settings while the ship runs switches the map and the ship sails on', async ({
    page,
  }) => {
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await openApp(page);
    await page.getByRole('button', { name: 'Start' }).click();
    await page.getByLabel('Time acceleration').selectOption('10');
    const before = await waitForSimTime(page, 20);
    await page.getByText('Settings', { exact: true }).click();
    await page.getByRole('button', { name: 'Apply map settings' }).click();
    await expect(page.locator('.leaflet-container')).toBeVisible();
    const after = await waitForSimTime(page, before.tS + 30);
    expect(after.ships[0].distanceRunM).toBeGreaterThan(before.ships[0].distanceRunM);
    await expect.poll(() => page.evaluate(() => window.__mts.map().trailVertexCount(0))).toBeGreaterThan(0);
    expect(errors).toEqual([]);
  });
});
