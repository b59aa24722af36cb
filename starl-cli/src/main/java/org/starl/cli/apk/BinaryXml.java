package org.starl.cli.apk;

import java.io.ByteArrayOutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * An XML document in Android's compiled ("binary") XML form, the form an APK's
 * {@code AndroidManifest.xml} must have: a string pool, a map from the first strings (the
 * attribute names) to the framework's attribute resource ids, and a stream of namespace and
 * element chunks. This is the layout of the platform's {@code ResourceTypes.h}
 * ({@code ResXMLTree_*}, {@code ResStringPool_header}, {@code Res_value}); every number is
 * little-endian. The package manager looks attributes up by their resource id, so an
 * attribute of the {@code android:} namespace must be given its id.
 */
final class BinaryXml {
    /** The {@code android:} namespace. */
    static final String ANDROID = "http://schemas.android.com/apk/res/android";

    private static final int RES_STRING_POOL = 0x0001;
    private static final int RES_XML = 0x0003;
    private static final int RES_XML_START_NAMESPACE = 0x0100;
    private static final int RES_XML_END_NAMESPACE = 0x0101;
    private static final int RES_XML_START_ELEMENT = 0x0102;
    private static final int RES_XML_END_ELEMENT = 0x0103;
    private static final int RES_XML_RESOURCE_MAP = 0x0180;

    private static final int TYPE_STRING = 0x03;
    private static final int TYPE_INT_DEC = 0x10;
    private static final int TYPE_INT_HEX = 0x11;
    private static final int TYPE_INT_BOOLEAN = 0x12;
    private static final int NONE = 0xFFFFFFFF;

    /** One attribute: its namespace (null for none), name, resource id (0 for none) and typed value. */
    record Attribute(String namespace, String name, int resourceId, int type, String text, int data) {
        static Attribute string(String name, int resourceId, String value) {
            return new Attribute(ANDROID, name, resourceId, TYPE_STRING, value, 0);
        }

        static Attribute integer(String name, int resourceId, int value) {
            return new Attribute(ANDROID, name, resourceId, TYPE_INT_DEC, null, value);
        }

        static Attribute flags(String name, int resourceId, int value) {
            return new Attribute(ANDROID, name, resourceId, TYPE_INT_HEX, null, value);
        }

        static Attribute bool(String name, int resourceId, boolean value) {
            return new Attribute(ANDROID, name, resourceId, TYPE_INT_BOOLEAN, null, value ? NONE : 0);
        }

        /** An attribute of no namespace, such as the manifest's {@code package}. */
        static Attribute plain(String name, String value) {
            return new Attribute(null, name, 0, TYPE_STRING, value, 0);
        }
    }

    /** An element with its attributes and children. */
    record Element(String name, List<Attribute> attributes, List<Element> children) {
    }

    private BinaryXml() {
    }

    /** {@code root} with the {@code android} prefix declared on it, compiled. */
    static byte[] compile(Element root) {
        Strings strings = new Strings();
        collectAttributeNames(root, strings);
        strings.closeResourceMap();
        strings.index("android");
        strings.index(ANDROID);
        collectOtherStrings(root, strings);

        ByteArrayOutputStream body = new ByteArrayOutputStream();
        body.writeBytes(strings.pool());
        body.writeBytes(strings.resourceMap());
        body.writeBytes(namespace(RES_XML_START_NAMESPACE, strings));
        writeElement(root, strings, body);
        body.writeBytes(namespace(RES_XML_END_NAMESPACE, strings));

        ByteBuffer file = little(8 + body.size());
        file.putShort((short) RES_XML).putShort((short) 8).putInt(8 + body.size()).put(body.toByteArray());
        return file.array();
    }

    private static void collectAttributeNames(Element element, Strings strings) {
        for (Attribute a : element.attributes()) {
            if (a.resourceId() != 0) {
                strings.attributeName(a.name(), a.resourceId());
            }
        }
        for (Element child : element.children()) {
            collectAttributeNames(child, strings);
        }
    }

    private static void collectOtherStrings(Element element, Strings strings) {
        strings.index(element.name());
        for (Attribute a : element.attributes()) {
            strings.index(a.name());
            if (a.text() != null) {
                strings.index(a.text());
            }
        }
        for (Element child : element.children()) {
            collectOtherStrings(child, strings);
        }
    }

    private static byte[] namespace(int type, Strings strings) {
        ByteBuffer b = little(24);
        b.putShort((short) type).putShort((short) 16).putInt(24);
        b.putInt(1).putInt(NONE); // line number, no comment
        b.putInt(strings.index("android")).putInt(strings.index(ANDROID));
        return b.array();
    }

    private static void writeElement(Element element, Strings strings, ByteArrayOutputStream out) {
        // The framework expects the attributes of an element ordered by resource id; those without come last.
        List<Attribute> attributes = new ArrayList<>(element.attributes());
        attributes.sort(Comparator.comparingLong(a -> a.resourceId() == 0 ? Long.MAX_VALUE : a.resourceId() & 0xFFFFFFFFL));
        int size = 16 + 20 + 20 * attributes.size();
        ByteBuffer b = little(size);
        b.putShort((short) RES_XML_START_ELEMENT).putShort((short) 16).putInt(size);
        b.putInt(1).putInt(NONE);
        b.putInt(NONE).putInt(strings.index(element.name()));
        b.putShort((short) 20).putShort((short) 20).putShort((short) attributes.size());
        b.putShort((short) 0).putShort((short) 0).putShort((short) 0); // no id, class or style attribute
        for (Attribute a : attributes) {
            b.putInt(a.namespace() == null ? NONE : strings.index(a.namespace()));
            b.putInt(strings.index(a.name()));
            int text = a.text() == null ? NONE : strings.index(a.text());
            b.putInt(text);
            b.putShort((short) 8).put((byte) 0).put((byte) a.type());
            b.putInt(a.text() == null ? a.data() : text);
        }
        out.writeBytes(b.array());
        for (Element child : element.children()) {
            writeElement(child, strings, out);
        }
        ByteBuffer end = little(24);
        end.putShort((short) RES_XML_END_ELEMENT).putShort((short) 16).putInt(24);
        end.putInt(1).putInt(NONE);
        end.putInt(NONE).putInt(strings.index(element.name()));
        out.writeBytes(end.array());
    }

    private static ByteBuffer little(int size) {
        return ByteBuffer.allocate(size).order(ByteOrder.LITTLE_ENDIAN);
    }

    /** The string pool: attribute names with resource ids first, in the resource map's order. */
    private static final class Strings {
        private final Map<String, Integer> indices = new LinkedHashMap<>();
        private final List<Integer> resourceIds = new ArrayList<>();
        private boolean mapClosed;

        void attributeName(String name, int resourceId) {
            Integer known = indices.get(name);
            if (known != null) {
                if (resourceIds.get(known) != resourceId) {
                    throw new IllegalArgumentException("attribute " + name + " given two resource ids");
                }
                return;
            }
            indices.put(name, indices.size());
            resourceIds.add(resourceId);
        }

        void closeResourceMap() {
            mapClosed = true;
        }

        int index(String text) {
            Integer known = indices.get(text);
            if (known != null) {
                return known;
            }
            if (!mapClosed) {
                throw new IllegalStateException("strings before the resource map is complete");
            }
            indices.put(text, indices.size());
            return indices.size() - 1;
        }

        /** UTF-16 strings: a length in code units, the units, a 0 terminator. */
        byte[] pool() {
            ByteArrayOutputStream data = new ByteArrayOutputStream();
            int[] offsets = new int[indices.size()];
            int i = 0;
            for (String text : indices.keySet()) {
                offsets[i++] = data.size();
                if (text.length() > 0x7FFF) {
                    throw new IllegalArgumentException("a manifest string longer than 32767 characters");
                }
                byte[] units = text.getBytes(StandardCharsets.UTF_16LE);
                data.write(text.length() & 0xFF);
                data.write(text.length() >> 8);
                data.writeBytes(units);
                data.write(0);
                data.write(0);
            }
            while (data.size() % 4 != 0) {
                data.write(0);
            }
            int headerSize = 28;
            int stringsStart = headerSize + 4 * offsets.length;
            int size = stringsStart + data.size();
            ByteBuffer b = little(size);
            b.putShort((short) RES_STRING_POOL).putShort((short) headerSize).putInt(size);
            b.putInt(offsets.length).putInt(0).putInt(0).putInt(stringsStart).putInt(0);
            for (int offset : offsets) {
                b.putInt(offset);
            }
            b.put(data.toByteArray());
            return b.array();
        }

        byte[] resourceMap() {
            ByteBuffer b = little(8 + 4 * resourceIds.size());
            b.putShort((short) RES_XML_RESOURCE_MAP).putShort((short) 8).putInt(8 + 4 * resourceIds.size());
            for (int id : resourceIds) {
                b.putInt(id);
            }
            return b.array();
        }
    }
}
