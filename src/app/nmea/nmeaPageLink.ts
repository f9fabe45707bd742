/**
 * Wires the NMEA link (nmeaLink.ts) into the page: the address from `?nmea=` (this page load only)
 * or else the one saved in Settings; the status light in the header; a loud message once when the
 * bridge cannot be reached or the connection drops; and a tick on each live frame record of the
 * run's event stream (app/run/runEvents.ts), so the sentences follow the run's simulated time.
 */
import { parseBridgeUrl } from '../../io/nmea/bridgeUrl';
import type { RunEvents } from '../run/runEvents';
import { NmeaLink, type NmeaLinkStatus } from './nmeaLink';

export interface NmeaPageLinkOptions {
  /** The status light (ui/nmeaStatus.ts). */
  readonly light: { show(s: NmeaLinkStatus): void };
  /** The run's event stream: the link sends from each live frame record. */
  readonly events: Pick<RunEvents, 'on'>;
  notify(message: string, kind?: 'info' | 'error'): void;
  /** Takes this link's outage message off the error banner once connected again. */
  clearProblem(): void;
  /** The address saved in Settings ('' = off). */
  readonly savedUrl: string;
  /** The page's query string (location.search). */
  readonly search: string;
}

export interface NmeaPageLink {
  readonly link: NmeaLink;
  /** The address in use at start ('' = off), for the Settings field. */
  readonly initialUrl: string;
  /** Uses a new address ('' = off), as entered in Settings. */
  apply(text: string): void;
}

export function mountNmeaPageLink(o: NmeaPageLinkOptions): NmeaPageLink {
  const light = o.light;
  let hadProblem = false;
  const link = new NmeaLink({
    status: (s) => {
      light.show(s);
      // The light keeps saying it; the banner says it once per outage.
      if (s.problem && !hadProblem) o.notify(s.message, 'error');
      hadProblem = s.problem;
      if (s.state === 'connected') {
        o.clearProblem();
        o.notify(s.message);
      }
    },
  });
  const apply = (text: string) => {
    if (text.trim() === '') return link.setUrl(null);
    const r = parseBridgeUrl(text);
    if (r.ok) link.setUrl(r.url);
    else link.refuse(r.message);
  };
  const initialUrl = new URLSearchParams(o.search).get('nmea') ?? o.savedUrl;
  apply(initialUrl);
  o.events.on('frame', (e) => {
    if (!e.catchUp) link.tick(e.frame);
  });
  return { link, initialUrl, apply };
}
