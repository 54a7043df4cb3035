// Headless Chromium for the web tests: Debian's /usr/bin/chromium (or $PAMOR_CHROMIUM), driven by
// the playwright-core that `npm ci` installed in plugins/web/ui. Software WebGL (SwiftShader), and
// no background connections: the machine has no network, and the tests run where only lo exists.
import { createRequire } from 'node:module';

export async function launchChromium(uiDir) {
  const { chromium } = createRequire(`${uiDir}/package.json`)('playwright-core');
  return chromium.launch({
    executablePath: process.env.PAMOR_CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--use-angle=swiftshader', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
}

/// A check that prints its line and remembers a failure; `failures` is the list.
export function checker() {
  const failures = [];
  const check = (ok, what) => {
    console.log(`${ok ? 'ok:  ' : 'FAIL:'} ${what}`);
    if (!ok) failures.push(what);
  };
  return { check, failures };
}
