/**
 * The NMEA bridge's status light in the page header: grey connecting, green connected, red when the
 * bridge cannot be reached or the connection dropped (with the reason and the retry in words).
 * Hidden while the link is off. The words are the light's accessible name, so a screen reader
 * hears the state too.
 */
import type { NmeaLinkStatus } from '../app/nmea/nmeaLink';

const STYLE = `
.mts-nmea { display: inline-flex; align-items: center; gap: 0.4rem; font-size: 0.85rem; max-width: 38rem; }
.mts-nmea[hidden] { display: none; }
.mts-nmea-light { width: 0.8rem; height: 0.8rem; border-radius: 50%; flex: none; background: #9fb3c8;
  box-shadow: 0 0 0 2px rgba(255,255,255,.6); }
.mts-nmea[data-state=connected] .mts-nmea-light { background: #2fb344; }
.mts-nmea[data-state=retrying] .mts-nmea-light, .mts-nmea[data-state=refused] .mts-nmea-light { background: #e03131; }
.mts-nmea[data-state=connecting] .mts-nmea-light { background: #f59f00; }
`;

export interface NmeaStatusLight {
  readonly element: HTMLElement;
  show(s: NmeaLinkStatus): void;
}

export function mountNmeaStatus(container: HTMLElement): NmeaStatusLight {
  if (!document.getElementById('mts-nmea-style')) {
    const st = document.createElement('style');
    st.id = 'mts-nmea-style';
    st.textContent = STYLE;
    document.head.append(st);
  }
  const el = document.createElement('div');
  el.className = 'mts-nmea';
  el.setAttribute('role', 'status');
  el.setAttribute('aria-label', 'NMEA bridge');
  el.hidden = true;
  const light = document.createElement('span');
  light.className = 'mts-nmea-light';
  light.setAttribute('aria-hidden', 'true');
  const text = document.createElement('span');
  text.className = 'mts-nmea-text';
  el.append(light, text);
  container.append(el);
  return {
    element: el,
    show(s) {
      el.hidden = s.state === 'off';
      el.dataset.state = s.state;
      text.textContent = s.message;
    },
  };
}
