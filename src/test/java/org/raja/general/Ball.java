package org.raja.general;

import org.raja.LightRay;
import org.raja.Point3D;
import org.raja.Ray;
import org.raja.Surface;
import org.raja.Vector3D;
import org.raja.form.Form;
import org.raja.geometry.LocalGeometry;

/**
 * A ball that is a {@link Form} but not a {@code BasicForm}: its own intersection code, on
 * objects, honouring the general-form contract (it is its own {@link Surface} and drops the
 * starting point of a ray that starts on it by the orientation rule).
 */
final class Ball implements Form, Surface {
    private final Point3D c;
    private final double r;

    Ball(Point3D center, double radius) {
        this.c = center;
        this.r = radius;
    }

    @Override
    public Vector3D normal(double x, double y, double z) {
        return new Vector3D(x - c.getX(), y - c.getY(), z - c.getZ()).normalize();
    }

    @Override
    public LocalGeometry intersection(Ray ray) {
        Point3D o = ray.getOrigin();
        Vector3D d = ray.getDirection();
        Vector3D f = new Vector3D(o.getX() - c.getX(), o.getY() - c.getY(), o.getZ() - c.getZ());
        double b = f.dot(d);
        double disc = b * b - (f.dot(f) - r * r);
        if (!(disc >= 0)) {
            return null;
        }
        double s = Math.sqrt(disc);
        boolean fromHere = ray.getOriginSurface() == this;
        for (double t : new double[] {-b - s, -b + s}) {
            if (!(t > 0)) {
                continue;
            }
            Point3D p = ray.pointAt(t);
            if (fromHere && ray.getOriginDot() * normal(p.getX(), p.getY(), p.getZ()).dot(d) > 0) {
                continue; // the starting point found again
            }
            return LocalGeometry.of(p.getX(), p.getY(), p.getZ(), this, false);
        }
        return null;
    }

    @Override
    public boolean intersects(LightRay ray) {
        LocalGeometry g = intersection(ray);
        return g != null && ray.getOrigin().distance(g) < ray.getDistance();
    }

    private boolean isOwnHit(Point3D p) {
        return p instanceof LocalGeometry && ((LocalGeometry) p).getSurface() == this;
    }

    @Override
    public boolean contains(Point3D p) {
        return isOwnHit(p) || p.distance(c) <= r;
    }

    @Override
    public boolean strictlyContains(Point3D p) {
        return !isOwnHit(p) && p.distance(c) < r;
    }

    @Override
    public String toString() {
        return "Ball[" + c + ", " + r + "]";
    }
}
