export function startPreview(root?: string): Promise<{ url: string; stop: () => void }>;
