// A worker thread's entry: worker_threads do not inherit tsx's loader (Node 20), so the thread
// registers it itself and then imports the TypeScript entry it was given.
import { workerData } from 'node:worker_threads';
import { register } from 'tsx/esm/api';

register();
await import(workerData.entry);
