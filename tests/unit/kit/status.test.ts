// The notices role="status" shows (src/kit/status.ts): the parameter named by its label in the
// page's language, the kit's own keys (present) named in words, never the raw key alone.
import { describe, expect, it } from 'vitest';
import { noticeText } from '../../../src/kit/status';
import { ui } from '../../../src/kit/ui';
import { angle } from '../../../src/kit/params';

const theta = angle('theta', { fr: 'Angle θ', en: 'Angle θ' }, { min: 0, max: 360, step: 1, default: 30 });

describe('noticeText', () => {
  it('names a clamped parameter by its label and says the value used', () => {
    const text = noticeText({ param: 'theta', kind: 'clamped', given: '999', used: '360' }, [theta], 'en', ui.en);
    expect(text).toBe('Angle θ = 999 is outside the allowed range: 360 is used instead.');
  });

  it('names the presentation mode in words in each language', () => {
    const n = { param: 'present', kind: 'invalid', given: 'yes', used: '0' } as const;
    expect(noticeText(n, [theta], 'fr', ui.fr)).toContain('le mode présentation (present)');
    expect(noticeText(n, [theta], 'en', ui.en)).toContain('presentation mode (present)');
    // French quotes with their narrow no-break spaces (typography.ts)
    expect(noticeText(n, [theta], 'fr', ui.fr)).toContain('«\u202Fyes\u202F»');
  });

  it('names embed in words in each language', () => {
    const n = { param: 'embed', kind: 'invalid', given: 'oui', used: '0' } as const;
    expect(noticeText(n, [theta], 'fr', ui.fr)).toBe('La valeur «\u202Foui\u202F» donnée pour l’affichage intégré (embed) n’est pas valable\u202F: 0 est utilisé.');
    expect(noticeText(n, [theta], 'en', ui.en)).toBe('The value “oui” given for the embedded view (embed) is not valid: 0 is used instead.');
  });
});
