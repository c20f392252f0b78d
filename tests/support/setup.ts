// Registered for every unit test: the custom matchers, and fast-check with a fixed seed so a
// failing property reproduces on every machine (override with FC_SEED=… to explore).
import fc from 'fast-check';
import './matchers';

fc.configureGlobal({ seed: Number(process.env.FC_SEED ?? 20261213), numRuns: 300 });
