package local.kb.grasp.poses;

/**
 * Indices ordered by a key, without boxing them into {@code Integer}s for a comparator: the
 * resting placements sort some ten thousand triangles several times per part, and on a cold
 * virtual machine the boxed sort cost more than the convex hull.
 */
final class Order {
    private Order() {}

    /** 0 … n−1 ordered by {@code keys} ascending; equal keys keep index order (a stable merge sort). */
    static int[] ascending(double[] keys) {
        int n = keys.length;
        int[] a = new int[n], b = new int[n];
        for (int i = 0; i < n; i++) {
            a[i] = i;
        }
        for (int width = 1; width < n; width *= 2) {
            for (int lo = 0; lo < n; lo += 2 * width) {
                int mid = Math.min(lo + width, n), hi = Math.min(lo + 2 * width, n);
                int i = lo, j = mid, k = lo;
                while (i < mid && j < hi) {
                    b[k++] = keys[a[j]] < keys[a[i]] ? a[j++] : a[i++];
                }
                while (i < mid) {
                    b[k++] = a[i++];
                }
                while (j < hi) {
                    b[k++] = a[j++];
                }
            }
            int[] s = a;
            a = b;
            b = s;
        }
        return a;
    }
}
