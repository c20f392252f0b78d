export const chromiumPath: string;
export const missingChromiumMessage: string;
export const chromiumArgs: string[];
