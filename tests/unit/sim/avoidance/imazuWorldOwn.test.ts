/** Imazu's situations through the world, only the own ship keeping a lookout (imazuWorldSuite.ts). */
import { imazuWorldSuite } from './imazuWorldSuite';

imazuWorldSuite(false);
