import { ESLint } from 'eslint';
import { describe, expect, it } from 'vitest';

// The layer table in eslint.config.js, run on code as it would stand in a file of src/.
const eslint = new ESLint({ cwd: process.cwd() });
async function layerErrors(filePath: string, code: string): Promise<string[]> {
  const [result] = await eslint.lintText(code, { filePath });
  return result.messages.filter((m) => m.ruleId === 'layers/allowed-imports').map((m) => m.message);
}

describe('the allowed-imports table (eslint.config.js)', () => {
  it('refuses an import against the layers: the pure core reaching up into the app', async () => {
    const errors = await layerErrors(
      'src/sim/x.ts',
      "import { SimLoop } from '../app/run/loop';\nexport const x = SimLoop;\n",
    );
    expect(errors).toEqual([expect.stringContaining('src/sim/ may import only units, geo')]);
  });

  it('allows an import the table gives (the app reads sim/), and any import inside a folder', async () => {
    expect(
      await layerErrors(
        'src/app/run/x.ts',
        "import { World } from '../../sim/world';\nexport const x = World;\n",
      ),
    ).toEqual([]);
    expect(
      await layerErrors('src/app/run/x.ts', "import { SimLoop } from './loop';\nexport const x = SimLoop;\n"),
    ).toEqual([]);
  });

  it('keeps the map providers behind map/: no Leaflet and no map/offline outside them', async () => {
    expect(await layerErrors('src/ui/x.ts', "import 'leaflet';\n")).toEqual([
      expect.stringContaining('Leaflet'),
    ]);
    expect(await layerErrors('src/app/x.ts', "import '../map/offline/tiles';\n")).toEqual([
      expect.stringContaining('src/map/offline/ is one map provider'),
    ]);
    expect(await layerErrors('src/map/offline/x.ts', "import 'leaflet';\n")).toEqual([]);
  });

  it('a folder with no row in the table is refused until it is given its place', async () => {
    expect(await layerErrors('src/elsewhere/x.ts', "import '../units/units';\n")).toEqual([
      expect.stringContaining('has no row in ALLOWED_IMPORTS'),
    ]);
  });

  it('sees workers too (new Worker(new URL(…, import.meta.url)))', async () => {
    const code =
      "export const w = () => new Worker(new URL('../app/traffic/encounterWorker.ts', import.meta.url));\n";
    expect(await layerErrors('src/sim/x.ts', code)).toHaveLength(1);
  });
});
