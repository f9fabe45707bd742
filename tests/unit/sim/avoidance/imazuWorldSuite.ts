/**
 * Imazu's 22 situations run through the WORLD (examples/imazu/, KVLCC2 ships under MMG on route
 * pilots, as the CLI runs them), in two variants: only the own ship keeps a lookout (the targets
 * hold their courses — and, blind, may meet each other at the common point: only the own ship's
 * encounters count there), and every ship keeps one. Each run must give: no collision, separation
 * never under 0.5 NM, every ship with a lookout back on her route at the end (within 0.25 L), and
 * a first action of the own ship that the rules fix: never to port, to starboard or slower where
 * she gives way to a head-on or crossing ship, none of her own while she only stands on and the
 * give-way ships act, and a stand-on action only at TCPA ≤ standOnActS.
 *
 * The cases the rules as built do not yet meet are listed in SHORT with what falls short; they
 * run as `it.fails` (so one that comes right shows up, and must then leave the list).
 * imazuWorldOwn.test.ts and imazuWorldAll.test.ts run the two variants.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { DEFAULT_AVOIDANCE } from '../../../../src/sim/avoidance/settings';
import { IMAZU_CASES } from './imazu';
import { runImazu } from './imazuWorld';
import { imazuFile, imazuScenario } from '../../../../scripts/imazu-examples';

const NM = 1852;
const KVLCC2_L = 320;
const SLOW = 120_000;

/** `${case}-${variant}`: what falls short (see the report). */
export const SHORT: Record<string, string> = {
  '4-own':
    'the stand-on ship acting alone at TCPA 360 s turns 45° too late for a KVLCC2: 0.43 NM (Rule 17(a)(ii) earlier, or a larger standOnActS)',
  '7-own': 'still beside the slow ship she overtakes at the end (1.1 km off her route)',
  '15-own': 'still beside the slow ship she overtakes at the end (1.1 km off her route)',
  '17-own': 'still beside the slow ship she overtakes at the end (1.1 km off her route)',
  '20-own': 'still beside the slow ship she overtakes at the end (1.3 km off her route)',
  '22-own': 'still beside the slow ship she overtakes at the end (1.1 km off her route)',
  '10-own':
    'her 20° alteration for the crosser puts her nearly on the course of the stand-on ship on her port side: 5 km off her route at the end',
  '7-all': 'the own ship is still beside the slow ship she overtakes at the end (1 km off her route)',
  '20-all': 'a target is still beside the slow ship at the end (1.3 km off her route)',
  '10-all': 'a target is 122 m off her route at the end',
  '12-all': 'a target is 854 m off her route at the end',
  '13-all': 'a target is 4.3 km off her route at the end',
  '15-all': 'two targets pass 0.40 NM apart (each plans as if the others held their course)',
  '17-all': 'two targets pass 0.18 NM apart; targets 820 and 549 m off their routes at the end',
  '22-all': 'two targets pass 0.40 NM apart (each plans as if the others held their course)',
};

/** The suite of one variant (two files, so that Vitest runs the two variants side by side). */
export function imazuWorldSuite(every: boolean): void {
  describe(`Imazu (1987) situations through the world, ${every ? 'every ship' : 'only the own ship'} keeping a lookout`, () => {
    it('the committed files are what scripts/imazu-examples.ts writes', () => {
      for (const c of IMAZU_CASES)
        expect(JSON.parse(readFileSync(imazuFile(c.n, every), 'utf8'))).toEqual(
          JSON.parse(JSON.stringify(imazuScenario(c, every))),
        );
    });

    for (const c of IMAZU_CASES) {
      const key = `${c.n}-${every ? 'all' : 'own'}`;
      const test = SHORT[key] ? it.fails : it;
      test(
        `case ${c.n} (${c.situations.join(', ')}), ${every ? 'every ship' : 'only the own ship'} keeping a lookout`,
        () => {
          const r = runImazu(imazuFile(c.n, every));
          expect(every ? r.collisions : r.ownCollisions).toBe(0);
          expect((every ? r.minSepM : r.ownSepM) / NM).toBeGreaterThanOrEqual(0.5);
          for (const off of r.offRouteM) expect(off).toBeLessThan(0.25 * KVLCC2_L);
          const giveWay = c.situations.filter((x) => x !== 'crossing-stand-on');
          const f = r.first;
          if (giveWay.length === 0) {
            // Rule 17: she stands on; she acts alone only when the give-way ship does not (and late)
            if (every) expect(f).toBeNull();
            else {
              expect(f?.kind).toBe('avoid_stand_on');
              expect(f!.tcpaS).toBeLessThanOrEqual(DEFAULT_AVOIDANCE.standOnActS);
              expect(f!.alterDeg).toBeGreaterThanOrEqual(0);
            }
            return;
          }
          expect(f).not.toBeNull();
          expect(f!.kind).not.toBe('avoid_stand_on');
          expect(c.situations[f!.other - 1]).not.toBe('crossing-stand-on');
          expect(f!.alterDeg).toBeGreaterThanOrEqual(0); // never to port
          if (giveWay.some((x) => x !== 'overtaking'))
            expect(f!.alterDeg > 0 || f!.speedFraction < 1).toBe(true);
          expect(f!.tS).toBeLessThan(1500 - DEFAULT_AVOIDANCE.standOnActS); // in ample time
        },
        SLOW,
      );
    }
  });
}
