/** What every helper of src/three is: an object to add to the scene, shown or hidden, and freed. */
import type { Object3D } from 'three';

export interface Helper<T extends Object3D = Object3D> {
  /** Add this to the scene. */
  readonly object: T;
  setVisible(visible: boolean): void;
  /** Free the GPU resources (geometries, materials, textures) of this helper. */
  dispose(): void;
}
