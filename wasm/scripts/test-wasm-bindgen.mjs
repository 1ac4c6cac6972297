// Runs the wrapper's wasm-bindgen tests (wasm/tests/) in both environments in one cargo call:
//   tests/node.rs     in Node
//   tests/browser.rs  in headless Chromium (wasm_bindgen_test_configure!(run_in_browser)),
//                     driven by chromedriver (/usr/bin/chromedriver or CHROMEDRIVER)
// with wasm-bindgen-test-runner (CLI 0.2.130) as the cargo runner for wasm32-unknown-unknown.
//
// Usage: node scripts/test-wasm-bindgen.mjs   (or `npm run test:wasm-bindgen` in wasm/)

import { execFileSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const crateDir = join(dirname(fileURLToPath(import.meta.url)), '..');
const env = { ...process.env, CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER: 'wasm-bindgen-test-runner' };
if (!env.CHROMEDRIVER && existsSync('/usr/bin/chromedriver')) env.CHROMEDRIVER = '/usr/bin/chromedriver';
if (!env.CHROMEDRIVER) throw new Error('set CHROMEDRIVER or put chromedriver at /usr/bin/chromedriver');

const args = ['test', '-p', 'ballcurve-wasm', '--target', 'wasm32-unknown-unknown', '--test', 'node', '--test', 'browser'];
console.error(`$ cargo ${args.join(' ')}`);
execFileSync('cargo', args, { cwd: crateDir, env, stdio: 'inherit' });
