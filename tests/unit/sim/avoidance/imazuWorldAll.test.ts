/** Imazu's situations through the world, every ship keeping a lookout (imazuWorldSuite.ts). */
import { imazuWorldSuite } from './imazuWorldSuite';

imazuWorldSuite(true);
