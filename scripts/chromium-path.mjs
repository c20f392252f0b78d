// Where the browser tests find Chromium: $CHROMIUM_PATH, else Debian's /usr/bin/chromium.
export const chromiumPath = process.env.CHROMIUM_PATH || '/usr/bin/chromium';
export const missingChromiumMessage =
  'Browser tests need Chromium: on Debian/Ubuntu, `apt-get install chromium` (or set CHROMIUM_PATH to a Chromium binary).';

// Flags that let headless Chromium render WebGL2 through SwiftShader on a machine without a GPU,
// and keep it from reaching for the network.
export const chromiumArgs = [
  '--no-sandbox',
  '--disable-gpu',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
];
