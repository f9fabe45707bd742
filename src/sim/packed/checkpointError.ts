/** A checkpoint that cannot be taken, decoded or restored; says why. */
export class CheckpointError extends Error {
  override name = 'CheckpointError';
}
