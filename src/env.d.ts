/// <reference types="vite/client" />
declare module 'virtual:built-lessons' {
  const slugs: readonly string[];
  export default slugs;
}
