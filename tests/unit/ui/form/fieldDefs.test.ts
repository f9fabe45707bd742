import { describe, expect, it } from 'vitest';
import { FIELD_DEFS, validateField } from '../../../../src/ui/form/fieldDefs';
import * as L from '../../../../src/io/scenarioLimits';
import { formatHeading, toDegMin } from '../../../../src/ui/format';

const def = (label: string) => FIELD_DEFS.find((d) => d.label === label)!;

describe('form fields', () => {
  it('keeps the exact accessible names the issue fixes', () => {
    expect(FIELD_DEFS.map((d) => d.label)).toEqual([
      'Latitude (°)',
      'Longitude (°)',
      'K′',
      'T′',
      'Ship length (m)',
      'Ship breadth (m)',
      'Ship speed (kn)',
      'Heading (°)',
      'Rudder velocity (°/s)',
      'Rudder command (°)',
    ]);
  });

  it('says why a value is refused, naming the field by its label', () => {
    expect(validateField(def('Ship speed (kn)'), '0')).toEqual({
      ok: false,
      message:
        "Ship speed (kn): must be at least 0.1: a ship slower than that does not answer its rudder (and Nomoto's K = K′U/L and T = T′L/U are undefined at rest).",
    });
    expect(validateField(def('K′'), 'abc')).toEqual({ ok: false, message: 'K′: "abc" is not a number.' });
    expect(validateField(def('Latitude (°)'), '')).toEqual({
      ok: false,
      message: 'Latitude (°): enter a number.',
    });
    expect(validateField(def('Latitude (°)'), '-89.5')).toEqual({
      ok: false,
      message: 'Latitude (°): must be at least -89.',
    });
    expect(validateField(def('Rudder command (°)'), '36')).toEqual({
      ok: false,
      message: 'Rudder command (°): must be at most 35.',
    });
    expect(validateField(def('Ship length (m)'), '1e3')).toEqual({
      ok: false,
      message: 'Ship length (m): must be at most 600.',
    });
    expect(validateField(def('Ship length (m)'), '12abc')).toMatchObject({ ok: false });
    expect(validateField(def('Heading (°)'), ' 90,5 ')).toEqual({ ok: true, value: 90.5 });
    expect(validateField(def('Rudder command (°)'), '-35')).toEqual({ ok: true, value: -35 });
  });

  it('"1,000" is refused as a thousands separator (never read as 1); a decimal comma still reads', () => {
    for (const t of ['1,000', '-1,000', '12,500', '1,000,000', '+250,000']) {
      const r = validateField(def('Ship length (m)'), t);
      expect(r.ok, t).toBe(false);
      if (!r.ok)
        expect(r.message).toMatch(/^Ship length \(m\): ".*" looks like a number with a thousands separator/);
    }
    expect(validateField(def('Ship length (m)'), '1,000').ok).toBe(false);
    expect(validateField(def('Ship speed (kn)'), '15,5')).toEqual({ ok: true, value: 15.5 });
    expect(validateField(def('T′'), '0,125')).toEqual({ ok: true, value: 0.125 });
    expect(validateField(def('Ship length (m)'), '1,0000')).toEqual({ ok: true, value: 1 });
    expect(validateField(def('Ship length (m)'), '1.000,5').ok).toBe(false);
  });

  it('the ranges are the scenario file’s (io/scenarioLimits.ts), not the form’s own', () => {
    const range = (label: string) => {
      const d = def(label);
      return [d.min, d.minInclusive, d.max];
    };
    expect(range('Latitude (°)')).toEqual([-L.MAX_ABS_LAT_DEG, true, L.MAX_ABS_LAT_DEG]);
    expect(range('Ship length (m)')).toEqual([L.MIN_LENGTH_M, true, L.MAX_LENGTH_M]);
    expect(range('Ship breadth (m)')).toEqual([0, false, L.MAX_BREADTH_M]);
    expect(range('Ship speed (kn)')).toEqual([L.MIN_SPEED_KN, true, L.MAX_SPEED_KN]);
    expect(range('Heading (°)')).toEqual([-L.MAX_ABS_HEADING_DEG, true, L.MAX_ABS_HEADING_DEG]);
    expect(range('Rudder velocity (°/s)')).toEqual([
      L.MIN_RUDDER_RATE_DEG_PER_S,
      true,
      L.MAX_RUDDER_RATE_DEG_PER_S,
    ]);
    expect(range('K′')).toEqual([0, false, L.MAX_K_PRIME]);
    expect(range('T′')).toEqual([0, false, L.MAX_T_PRIME]);
  });

  it('every default is valid', () => {
    for (const d of FIELD_DEFS) expect(validateField(d, String(d.defaultValue)).ok, d.label).toBe(true);
  });

  it('formats degrees-and-minutes and headings as a bridge shows them', () => {
    expect(toDegMin(22.2, 'lat')).toBe('22° 12.000′ N');
    expect(toDegMin(-33.925, 'lat')).toBe('33° 55.500′ S');
    expect(toDegMin(-0.5, 'lng')).toBe('0° 30.000′ W');
    expect(toDegMin(91.99999999, 'lng')).toBe('92° 00.000′ E');
    expect(formatHeading(5.04)).toBe('005.0');
    expect(formatHeading(359.97)).toBe('000.0');
  });
});
