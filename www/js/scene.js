// The default scene: the page opens on it, the embed shows it.

export const DEFAULT_SCENE = Object.freeze({
  path: {
    kind: "catmull-rom",
    closed: true,
    points: [
      [170, 300],
      [330, 120],
      [560, 170],
      [800, 110],
      [780, 440],
      [480, 480],
      [300, 420],
    ],
  },
  duration: 6,
});
