/**
 * One small line drawing per lesson for the home page: static SVG, no WebGL context per card.
 * Drawn in a 120×80 box with the site's axis colours (i red, j green, k blue).
 */
const axes = (x: number, y: number, s = 1) =>
  `<path d="M${x} ${y}l${28 * s} 12" class="ax-i"/><path d="M${x} ${y}l${-22 * s} 12" class="ax-j"/><path d="M${x} ${y}v${-30 * s}" class="ax-k"/>`;

const drawings: Record<string, string> = {
  coordinates:
    axes(60, 52) +
    `<path d="M60 52L84 30" class="ink"/><circle cx="84" cy="30" r="3.5" class="dot"/>` +
    `<path d="M60 36a16 16 0 0 1 12 4" class="arc"/><path d="M84 30v30" class="dash"/><path d="M60 52L84 60" class="dash"/>`,
  homogeneous:
    `<rect x="14" y="40" width="26" height="26" class="ghost"/><path d="M40 53h14" class="ink arrow"/>` +
    `<rect x="62" y="18" width="26" height="26" transform="rotate(25 75 31)" class="fill"/>` +
    `<text x="70" y="74" class="label">M₂ M₁</text>`,
  frames:
    axes(30, 62, 0.8) +
    `<g transform="translate(82 40) rotate(-20)"><path d="M0 0h22" class="ax-i"/><path d="M0 0v-22" class="ax-k"/><path d="M0 0l-14 10" class="ax-j"/></g>` +
    `<path d="M30 62Q55 40 82 40" class="dash"/>`,
  camera:
    axes(40, 58, 0.8) +
    `<path d="M92 18l-18 10v14l18 10z" class="fill"/><path d="M74 35L44 56" class="dash"/>` +
    `<text x="94" y="70" class="label">C</text>`,
  'look-at':
    `<circle cx="30" cy="56" r="4" class="dot"/><path d="M86 20L34 53" class="ink arrow"/>` +
    `<path d="M86 20h18" class="ax-i"/><path d="M86 20v-14" class="ax-k"/><circle cx="86" cy="20" r="3" class="dot"/>` +
    `<text x="54" y="30" class="label">N</text>`,
  projection:
    `<circle cx="14" cy="44" r="3" class="dot"/><path d="M14 44L106 16M14 44L106 72" class="dash"/>` +
    `<path d="M62 22v44" class="ink"/><path d="M96 26v24" class="fill-line"/><path d="M14 44L96 26" class="ink"/>` +
    `<circle cx="62" cy="33" r="3" class="dot"/>`,
  'quaternion-algebra':
    `<text x="16" y="34" class="big">ij = k</text><text x="16" y="64" class="big">ji = −k</text>`,
  'quaternion-rotation':
    `<ellipse cx="60" cy="44" rx="40" ry="14" class="ghost"/><path d="M60 70V12" class="ax-k arrow"/>` +
    `<path d="M24 50a40 14 0 0 0 60 6" class="arc"/><circle cx="84" cy="56" r="4" class="dot"/><circle cx="22" cy="46" r="3" class="dot-hollow"/>`,
  'quaternion-matrix':
    `<text x="3" y="30" class="label">[q₀, q⃗]</text><path d="M58 26h13" class="ink arrow"/>` +
    `<g class="grid"><rect x="76" y="14" width="34" height="34"/><path d="M76 25h34M76 36h34M87 14v34M98 14v34"/></g>` +
    `<rect x="76" y="14" width="11" height="11" class="fill"/><path d="M70 62H50" class="ink arrow"/>`,
  barr:
    `<path d="M40 70h40M40 70Q50 44 54 14M80 70Q70 44 66 14M54 14h12" class="ink"/>` +
    `<path d="M44 56h32M48 42h24M51 28h18" class="dash"/>`,
  ffd:
    `<g class="grid"><path d="M20 20h80M20 44h80M20 68h80M20 20v48M60 20v48M100 20v48"/></g>` +
    `<path d="M20 68Q60 10 100 44" class="ink"/><circle cx="60" cy="20" r="4" class="dot"/>` +
    `<circle cx="20" cy="44" r="2.5" class="dot-hollow"/><circle cx="100" cy="44" r="2.5" class="dot-hollow"/>`,
  effd:
    `<ellipse cx="60" cy="18" rx="34" ry="8" class="ink"/><ellipse cx="60" cy="66" rx="34" ry="8" class="ink"/>` +
    `<path d="M26 18v48M94 18v48M60 18v48" class="dash"/><circle cx="60" cy="18" r="4" class="dot"/><circle cx="60" cy="66" r="4" class="dot"/>`,
};

/** The SVG drawing of a lesson's card (an empty frame for an unknown slug). */
export function thumbnail(slug: string): string {
  return `<svg viewBox="0 0 120 80" width="120" height="80" focusable="false">${drawings[slug] ?? ''}</svg>`;
}
