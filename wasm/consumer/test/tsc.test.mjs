// TypeScript consumer test: `tsc --noEmit --strict` (TypeScript 7, `skipLibCheck: false`, so
// the package's own .d.ts files are checked too) over src/, whose every-export.ts uses every
// export of the package, under each compiler setting wasm/README.md declares supported — and
// the documented unsupported one (ES2022 libs without `ESNext.Disposable`) must still fail
// for the documented reason, so the README stays true.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const tsc = join(root, 'node_modules', '.bin', 'tsc');
const installed = join(root, 'node_modules', 'ballcurve');

function check(project) {
  assert.ok(existsSync(join(installed, 'package.json')),
    'ballcurve is not installed: run `npm test` (its pretest installs the packed tarball)');
  const r = spawnSync(tsc, ['--noEmit', '--strict', '-p', project], { cwd: root, encoding: 'utf8' });
  return { status: r.status, output: `${r.stdout}${r.stderr}` };
}

// The settings wasm/README.md ("TypeScript") lists as supported.
const SUPPORTED = {
  'tsconfig.json': 'target ES2022, lib ES2022 + ESNext.Disposable + DOM, moduleResolution bundler',
  'tsconfig.esnext.json': 'target ESNext (its default lib has Symbol.dispose), moduleResolution bundler',
  'tsconfig.node.json': 'module/moduleResolution nodenext (the "node" + "import" types of the exports map)',
};

for (const [project, what] of Object.entries(SUPPORTED)) {
  test(`tsc --strict passes: ${project} (${what})`, () => {
    const { status, output } = check(project);
    assert.equal(status, 0, output);
  });
}

test('tsc rejects ES2022 libs without ESNext.Disposable, because of [Symbol.dispose]()', () => {
  const { status, output } = check('tsconfig.es2022-only.json');
  assert.notEqual(status, 0, 'this setting now passes: update wasm/README.md ("TypeScript")');
  assert.match(output, /ballcurve\.d\.ts.*dispose/is, output);
});

test('src/every-export.ts imports every export of the package', () => {
  const dts = readFileSync(join(installed, 'web', 'ballcurve.d.ts'), 'utf8');
  const names = [...dts.matchAll(/^export (?:declare )?(?:class|function|interface|type|enum|const) (\w+)/gm)]
    .map((m) => m[1]);
  assert.ok(names.length > 10, `found only ${names}`);
  assert.match(dts, /^export default function/m);
  const src = readFileSync(join(root, 'src', 'every-export.ts'), 'utf8');
  const imported = new Set(src.match(/^import[^;]*from 'ballcurve';/ms)?.[0].match(/\w+/g));
  const missing = names.filter((n) => !imported.has(n));
  assert.deepEqual(missing, [], 'exports not used by src/every-export.ts');
});

test('src/every-fit-export.ts imports every export ballcurve/fit adds', () => {
  const exportsOf = (file) => [...readFileSync(join(installed, 'web', file), 'utf8')
    .matchAll(/^export (?:declare )?(?:class|function|interface|type|enum|const) (\w+)/gm)].map((m) => m[1]);
  const main = new Set(exportsOf('ballcurve.d.ts'));
  const fit = exportsOf('ballcurve_fit.d.ts');
  const missingFromFit = [...main].filter((n) => !fit.includes(n));
  assert.deepEqual(missingFromFit, [], 'ballcurve/fit is a superset of ballcurve');
  const added = fit.filter((n) => !main.has(n));
  assert.ok(added.includes('Spline') && added.includes('fitSpline'), `${added}`);
  const src = readFileSync(join(root, 'src', 'every-fit-export.ts'), 'utf8');
  const imported = new Set(src.match(/^import[^;]*from 'ballcurve\/fit';/ms)?.[0].match(/\w+/g));
  const missing = added.filter((n) => !imported.has(n));
  assert.deepEqual(missing, [], 'exports not used by src/every-fit-export.ts');
});
