// `npm pack` the built package (../pkg, from `npm run build` in wasm/) and install the tarball
// into this project's node_modules without touching package.json or the lockfile: the consumer
// tests see exactly the files a user downloads. Runs as `pretest`.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = fileURLToPath(new URL('..', import.meta.url));
const pkgDir = join(here, '..', 'pkg');
if (!existsSync(join(pkgDir, 'package.json'))) {
  throw new Error(`${pkgDir} has no package.json: run \`npm run build\` in wasm/ first`);
}
if (!existsSync(join(here, 'node_modules', '.bin', 'vite'))) {
  throw new Error('wasm/consumer/node_modules is missing: run `npm ci` in wasm/consumer first');
}
const npm = (args, cwd) =>
  execFileSync('npm', args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
const dir = mkdtempSync(join(tmpdir(), 'ballcurve-consumer-'));
try {
  const [packed] = JSON.parse(npm(['pack', '--json', '--pack-destination', dir], pkgDir));
  const tarball = join(dir, packed.filename);
  npm(['install', '--no-save', '--offline', '--no-audit', '--no-fund', tarball], here);
  console.log(`installed ${packed.filename} into wasm/consumer/node_modules`);
} finally {
  rmSync(dir, { recursive: true, force: true });
}
