package org.raja.io;

import java.util.List;
import java.util.Objects;
import java.util.function.BiConsumer;
import java.util.function.Function;

/**
 * How one class of the scene notation is read and written: its name in files, the Java
 * class it yields, its fields (or its count of positional numbers), and two functions. An
 * extension describes its own {@code BasicForm} or {@code Texture} with one of these and
 * registers it in a {@link SceneRegistry}; nothing is ever loaded by reflection from a name
 * in a file.
 *
 * <pre>{@code
 * ObjectType<Paraboloid> type = ObjectType.builder("com.example.Paraboloid", Paraboloid.class)
 *         .fields("apex", "axis", "curvature")
 *         .reader(r -> new Paraboloid(r.point("apex"), r.vector("axis"), r.number("curvature")))
 *         .writer((p, w) -> w.object("apex", p.getApex()).object("axis", p.getAxis())
 *                 .number("curvature", p.getCurvature()))
 *         .build();
 * }</pre>
 *
 * @param <T> the Java type of the objects
 */
public final class ObjectType<T> {
    private final String name;
    private final Class<T> javaClass;
    private final List<String> fields;
    private final int positional;
    private final Function<ObjectReader, ? extends T> reader;
    private final BiConsumer<? super T, ObjectWriter> writer;

    private ObjectType(Builder<T> b) {
        this.name = b.name;
        this.javaClass = b.javaClass;
        this.fields = List.copyOf(b.fields);
        this.positional = b.positional;
        this.reader = Objects.requireNonNull(b.reader, "reader");
        this.writer = b.writer;
    }

    /**
     * @param <T> the Java type
     * @param name the qualified name in files (dotted, e.g. {@code raja.shape.Sphere}); the
     *        last segment also serves as short name where it is unambiguous
     * @param javaClass the Java class the objects have
     * @return a builder
     */
    public static <T> Builder<T> builder(String name, Class<T> javaClass) {
        return new Builder<>(name, javaClass);
    }

    /** @return the qualified name */
    public String getName() {
        return name;
    }

    /** @return the short name (last segment of the qualified name) */
    public String getShortName() {
        return name.substring(name.lastIndexOf('.') + 1);
    }

    /** @return the Java class of the objects */
    public Class<T> getJavaClass() {
        return javaClass;
    }

    /** @return the field names (empty for a positional type) */
    public List<String> getFields() {
        return fields;
    }

    /** @return the number of positional numbers, 0 for a type with named fields */
    public int getPositional() {
        return positional;
    }

    /** @return whether objects of this type can be written back */
    public boolean isWritable() {
        return writer != null;
    }

    /** This type, its reader given the object through {@code wrap}: a registry's override. */
    ObjectType<T> withReaderOf(java.util.function.UnaryOperator<ObjectReader> wrap) {
        Builder<T> b = new Builder<>(name, javaClass);
        b.fields = fields;
        b.positional = positional;
        b.writer = writer;
        Function<ObjectReader, ? extends T> inner = reader;
        b.reader = r -> inner.apply(wrap.apply(r));
        return new ObjectType<>(b);
    }

    T read(ObjectReader r) {
        return reader.apply(r);
    }

    void write(Object value, ObjectWriter w) {
        writer.accept(javaClass.cast(value), w);
    }

    /**
     * Builds an {@link ObjectType}.
     *
     * @param <T> the Java type
     */
    public static final class Builder<T> {
        private final String name;
        private final Class<T> javaClass;
        private List<String> fields = List.of();
        private int positional;
        private Function<ObjectReader, ? extends T> reader;
        private BiConsumer<? super T, ObjectWriter> writer;

        private Builder(String name, Class<T> javaClass) {
            if (name == null || !Syntax.isClassName(name)) {
                throw new IllegalArgumentException("bad type name " + name);
            }
            this.name = name;
            this.javaClass = Objects.requireNonNull(javaClass, "javaClass");
        }

        /**
         * @param names the names of the fields a file may give
         * @return this builder
         */
        public Builder<T> fields(String... names) {
            for (String n : names) {
                if (!Syntax.isFieldName(n)) {
                    throw new IllegalArgumentException("bad field name " + n);
                }
            }
            this.fields = List.of(names);
            this.positional = 0;
            return this;
        }

        /**
         * @param count how many numbers the body holds ({@code { a ; b ; c }})
         * @return this builder
         */
        public Builder<T> positional(int count) {
            if (count < 1) {
                throw new IllegalArgumentException("positional count must be at least 1");
            }
            this.positional = count;
            this.fields = List.of();
            return this;
        }

        /**
         * @param reader makes the object from its fields
         * @return this builder
         */
        public Builder<T> reader(Function<ObjectReader, ? extends T> reader) {
            this.reader = reader;
            return this;
        }

        /**
         * @param writer writes the object's fields
         * @return this builder
         */
        public Builder<T> writer(BiConsumer<? super T, ObjectWriter> writer) {
            this.writer = writer;
            return this;
        }

        /** @return the type */
        public ObjectType<T> build() {
            return new ObjectType<>(this);
        }
    }
}
