/**
 * "Stored runs": what a fresh tab shows when other tabs (open or closed) have runs kept: one line
 * per run with a "Resume" button, and "Dismiss". Text only (a run's name never as HTML).
 */
export interface StoredRunLine {
  /** What the line says of the run ("Run at t = 120.0 s, 2 ships, saved 11:02"). */
  readonly text: string;
  resume(): void;
}

export interface StoredRunsList {
  show(lines: readonly StoredRunLine[]): void;
  hide(): void;
}

export function mountStoredRuns(after: HTMLElement): StoredRunsList {
  const box = document.createElement('section');
  box.className = 'notice stored-runs';
  box.setAttribute('aria-label', 'Stored runs');
  box.hidden = true;
  after.after(box);
  function hide(): void {
    box.hidden = true;
    box.replaceChildren();
  }
  return {
    show(lines) {
      box.replaceChildren();
      if (!lines.length) return hide();
      const head = document.createElement('p');
      head.textContent = `Runs kept by other tabs (${lines.length}): resume one here, or start anew.`;
      const list = document.createElement('ul');
      for (const line of lines) {
        const li = document.createElement('li');
        const button = document.createElement('button');
        button.type = 'button';
        button.textContent = 'Resume';
        button.addEventListener('click', () => {
          hide();
          line.resume();
        });
        li.append(line.text, ' ', button);
        list.append(li);
      }
      const dismiss = document.createElement('button');
      dismiss.type = 'button';
      dismiss.textContent = 'Dismiss';
      dismiss.addEventListener('click', hide);
      box.append(head, list, dismiss);
      box.hidden = false;
    },
    hide,
  };
}
