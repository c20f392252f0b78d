export function startStaticServer(root?: string): Promise<{ url: string; stop: () => void }>;
