/**
 * The page's issue-11 parts wired to the controller: the Engine telegraph panel (orders through
 * the one engine path, Controller.setEngineOrder) and the Environment panel (applied to, and shown
 * from, Controller.environment, which Start and Save scenario read). Kept here so main.ts only
 * mounts it.
 */
import type { Controller } from '../app/run/controller';
import type { ModelChoice } from '../app/form/formValues';
import { mountEnvironmentPanel } from './environmentPanel';
import { mountTelegraphPanel } from './controls/telegraphPanel';

export interface EnvironmentPage {
  /** The form's model changed: before a run, astern is offered for an MMG ship only. */
  formChanged(model: ModelChoice): void;
}

export function mountEnvironmentPage(container: HTMLElement, controller: Controller): EnvironmentPage {
  const telegraph = mountTelegraphPanel(container, (order) => controller.setEngineOrder(order, 'control'));
  telegraph.show(controller.telegraph.view());
  controller.events.on('telegraph', (e) => telegraph.show(e.telegraph));
  const env = mountEnvironmentPanel(container, (texts) => controller.environment.apply(texts));
  controller.environment.onChange((e) => env.show(e));
  // The run keeps the environment it started with.
  env.setRunning(controller.state !== 'idle');
  controller.events.on('state', (e) => env.setRunning(e.state !== 'idle'));
  return {
    formChanged(model) {
      if (controller.state === 'idle') controller.telegraph.setIdleAstern(model.type === 'mmg');
    },
  };
}
