#include "py_document.h"

#include "py_convert.h"
#include "py_simulation.h"

#include "document/asset_paths.h"
#include "document/document_error.h"
#include "document/examples.h"
#include "document/field_path.h"
#include "document/fields/field_json.h"
#include "document/fields/item_fields.h"
#include "document/scene_reader.h"
#include "document/scene_writer.h"
#include "document/templates.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

namespace ks::python {

namespace {

using doc::ItemKind;

QString keyOf(const ItemRef& ref, const QString& name)
{
    return ref.prefix.isEmpty() ? name : ref.prefix + QLatin1Char('.') + name;
}

QString pathOfRef(const ItemRef& ref)
{
    const QString item = doc::itemPath(ref.doc->scene, ref.kind, ref.id);
    return ref.prefix.isEmpty() ? item : doc::pathOf(item, ref.prefix);
}

/// The keys directly under the ref (fields and groups), for dir() and errors.
QStringList keysOf(const ItemRef& ref)
{
    QStringList out;
    const QString lead = ref.prefix.isEmpty() ? QString() : ref.prefix + QLatin1Char('.');
    for (const doc::FieldInfo* f : doc::fieldsOf(ref.kind)) {
        const QString key = QString::fromLatin1(f->key);
        if (!key.startsWith(lead))
            continue;
        if (ref.kind != ItemKind::Settings && ref.kind != ItemKind::ExportSettings
            && !doc::fieldApplies(ref.doc->scene, ref.kind, ref.id, *f))
            continue;
        const QString head = key.mid(lead.size()).section(QLatin1Char('.'), 0, 0);
        if (!out.contains(head))
            out << head;
    }
    return out;
}

void checkAlive(const ItemRef& ref)
{
    if (ref.kind == ItemKind::Settings || ref.kind == ItemKind::ExportSettings)
        return;
    if (!doc::fieldValue(ref.doc->scene, ref.kind, ref.id, *doc::fieldsOf(ref.kind).front()))
        throw py::value_error(QStringLiteral("%1 %2: the item was removed from the document")
                                  .arg(doc::listName(ref.kind))
                                  .arg(ref.id)
                                  .toStdString());
}

py::object getKey(const ItemRef& ref, const QString& key)
{
    checkAlive(ref);
    if (const doc::FieldInfo* f = doc::findField(ref.kind, key))
        return toPython(doc::fieldJson(ref.doc->scene, ref.kind, ref.id, *f));
    for (const doc::FieldInfo* f : doc::fieldsOf(ref.kind))
        if (QString::fromLatin1(f->key).startsWith(key + QLatin1Char('.')))
            return py::cast(ItemRef{ref.doc, ref.kind, ref.id, key});
    throw py::attribute_error(QStringLiteral("%1: unknown field \"%2\" (fields here: %3)")
                                  .arg(pathOfRef(ref), key.section(QLatin1Char('.'), -1), keysOf(ref).join(QStringLiteral(", ")))
                                  .toStdString());
}

void setKey(const ItemRef& ref, const QString& key, const py::handle& value)
{
    checkAlive(ref);
    const doc::FieldInfo* f = doc::findField(ref.kind, key);
    if (!f)
        throw py::attribute_error(QStringLiteral("%1: unknown field \"%2\" (fields here: %3)")
                                      .arg(pathOfRef(ref), key.section(QLatin1Char('.'), -1), keysOf(ref).join(QStringLiteral(", ")))
                                      .toStdString());
    const QString path = doc::fieldJsonPath(ref.doc->scene, ref.kind, ref.id, *f);
    doc::setFieldJson(ref.doc->scene, ref.kind, ref.id, *f, toJson(value, path));
}

QJsonObject itemJson(const ItemRef& ref)
{
    const QJsonObject root = doc::SceneWriter::sceneJson(ref.doc->scene);
    QJsonValue v = root.value(doc::listName(ref.kind));
    if (v.isArray()) {
        for (const QJsonValue& item : v.toArray())
            if (item.toObject().value(QStringLiteral("id")).toInteger() == ref.id)
                v = item;
    }
    if (!ref.prefix.isEmpty())
        for (const QString& k : ref.prefix.split(QLatin1Char('.')))
            v = v.toObject().value(k);
    return v.toObject();
}

std::vector<std::uint32_t> idsOf(const doc::Scene& scene, ItemKind kind)
{
    std::vector<std::uint32_t> out;
    auto collect = [&](const auto& items) {
        for (const auto& item : items) {
            if constexpr (requires { item.def.id; })
                out.push_back(item.def.id);
            else
                out.push_back(item.id);
        }
    };
    switch (kind) {
    case ItemKind::Source: collect(scene.sources); break;
    case ItemKind::Force: collect(scene.forces); break;
    case ItemKind::Shape: collect(scene.shapes); break;
    case ItemKind::Keyframe: collect(scene.keyframes); break;
    case ItemKind::Obstacle: collect(scene.obstacles); break;
    case ItemKind::Settings:
    case ItemKind::ExportSettings: break;
    }
    return out;
}

const char* className(ItemKind kind)
{
    switch (kind) {
    case ItemKind::Settings: return "Settings";
    case ItemKind::ExportSettings: return "ExportSettings";
    case ItemKind::Source: return "Source";
    case ItemKind::Force: return "Force";
    case ItemKind::Shape: return "Shape";
    case ItemKind::Keyframe: return "Keyframe";
    case ItemKind::Obstacle: return "Obstacle";
    }
    return "Item";
}

ItemRef itemAt(const ItemList& list, const py::handle& key)
{
    const std::vector<std::uint32_t> ids = idsOf(list.doc->scene, list.kind);
    if (py::isinstance<py::int_>(key)) {
        long long i = key.cast<long long>();
        const long long n = static_cast<long long>(ids.size());
        if (i < 0)
            i += n;
        if (i < 0 || i >= n)
            throw py::index_error(QStringLiteral("%1[%2]: the list has %3 items")
                                      .arg(doc::listName(list.kind))
                                      .arg(key.cast<long long>())
                                      .arg(n)
                                      .toStdString());
        return ItemRef{list.doc, list.kind, ids[static_cast<std::size_t>(i)], {}};
    }
    if (!py::isinstance<py::str>(key))
        throw py::type_error("items are found by index (int), or by name, id or kind (str)");
    try {
        return ItemRef{list.doc, list.kind, doc::findItem(list.doc->scene, list.kind, toQString(key)), {}};
    } catch (const doc::DocumentError& e) {
        throw py::key_error(e.what());
    }
}

DocumentPtr openDocument(const std::string& file)
{
    const QString path = QString::fromStdString(file);
    const QFileInfo info(path);
    if (!info.exists())
        throw py::value_error(QStringLiteral("%1: no such file").arg(path).toStdString());
    ensureApplication();
    auto state = std::make_shared<DocumentState>();
    {
        py::gil_scoped_release release;
        state->scene = doc::SceneReader::readFile(info.absoluteFilePath());
    }
    state->baseDir = info.absoluteDir();
    state->path = info.absoluteFilePath();
    return state;
}

doc::TemplateKind templateKind(const std::string& name)
{
    static const std::pair<const char*, doc::TemplateKind> kinds[] = {
        {"smoke-forms-text", doc::TemplateKind::SmokeFormsText},
        {"sand-pours-into-shape", doc::TemplateKind::SandPoursIntoShape},
        {"image-dissolve-and-reform", doc::TemplateKind::ImageDissolveAndReform},
        {"morph-a-to-b", doc::TemplateKind::MorphAToB},
        {"million-particles", doc::TemplateKind::MillionParticles},
        {"empty", doc::TemplateKind::Empty},
    };
    QStringList names;
    for (const auto& [n, k] : kinds) {
        if (name == n)
            return k;
        names << QLatin1String(n);
    }
    throw py::value_error(QStringLiteral("template: unknown template \"%1\" (expected one of %2)")
                              .arg(QString::fromStdString(name), names.join(QStringLiteral(", ")))
                              .toStdString());
}

} // namespace

void bindDocument(py::module_& m)
{
    py::class_<ItemRef>(m, "Item", "An item of a document (or its settings): its fields are attributes named by "
                                   "their JSON keys; nested keys are groups (keyframe.hold.stiffness).")
        .def("__getattr__", [](const ItemRef& r, const std::string& name) { return getKey(r, keyOf(r, QString::fromStdString(name))); })
        .def("__setattr__", [](const ItemRef& r, const std::string& name, const py::object& v) {
            setKey(r, keyOf(r, QString::fromStdString(name)), v);
        })
        .def("__getitem__", [](const ItemRef& r, const std::string& key) { return getKey(r, keyOf(r, QString::fromStdString(key))); })
        .def("__setitem__", [](const ItemRef& r, const std::string& key, const py::object& v) {
            setKey(r, keyOf(r, QString::fromStdString(key)), v);
        })
        .def("__dir__", [](const ItemRef& r) {
            py::list out;
            for (const QString& k : keysOf(r))
                out.append(toPy(k));
            return out;
        })
        .def("keys", [](const ItemRef& r) {
            py::list out;
            for (const QString& k : keysOf(r))
                out.append(toPy(k));
            return out;
        }, "The fields (and groups of fields) of this item that apply to it.")
        .def("to_dict", [](const ItemRef& r) { checkAlive(r); return toPython(itemJson(r)); },
             "The item as its JSON object in a file.")
        .def_property_readonly("json_path", [](const ItemRef& r) { return toPy(pathOfRef(r)); },
                               "Where the item is in the file, e.g. forces[0].")
        .def("__eq__", [](const ItemRef& a, const ItemRef& b) {
            return a.doc == b.doc && a.kind == b.kind && a.id == b.id && a.prefix == b.prefix;
        })
        .def("__repr__", [](const ItemRef& r) {
            const QString name = doc::itemName(r.doc->scene, r.kind, r.id);
            return toPy(QStringLiteral("<keyswarm.%1 %2%3>")
                            .arg(QLatin1String(className(r.kind)), pathOfRef(r),
                                 name.isEmpty() ? QString() : QStringLiteral(" \"%1\"").arg(name)));
        });

    py::class_<ItemList>(m, "ItemList", "The items of one kind, found by index, name, id (as a str) or kind.")
        .def("__len__", [](const ItemList& l) { return idsOf(l.doc->scene, l.kind).size(); })
        .def("__getitem__", &itemAt)
        .def("__contains__", [](const ItemList& l, const py::handle& key) {
            try {
                itemAt(l, key);
                return true;
            } catch (const py::key_error&) {
                return false;
            } catch (const py::index_error&) {
                return false;
            }
        })
        .def("__iter__", [](const ItemList& l) {
            py::list out;
            for (std::uint32_t id : idsOf(l.doc->scene, l.kind))
                out.append(py::cast(ItemRef{l.doc, l.kind, id, {}}));
            return py::iter(out);
        })
        .def("add", [](const ItemList& l, const py::kwargs& fields) {
            QJsonObject json = toJson(fields, doc::listName(l.kind)).toObject();
            const std::uint32_t id = doc::addItemJson(l.doc->scene, l.kind, json);
            return ItemRef{l.doc, l.kind, id, {}};
        }, "Adds an item from its fields (the JSON keys of a file's item; nested ones as dicts) and returns it.")
        .def("remove", [](const ItemList& l, const py::handle& key) {
            ItemRef r = py::isinstance<ItemRef>(key) ? key.cast<ItemRef>() : itemAt(l, key);
            doc::removeItem(l.doc->scene, l.kind, r.id);
        }, "Removes an item (itself, or its index, name or id); refused while other items use it.")
        .def("__repr__", [](const ItemList& l) {
            QStringList names;
            for (std::uint32_t id : idsOf(l.doc->scene, l.kind)) {
                const QString n = doc::itemName(l.doc->scene, l.kind, id);
                names << (n.isEmpty() ? QString::number(id) : QStringLiteral("\"%1\"").arg(n));
            }
            return toPy(QStringLiteral("<keyswarm.ItemList %1: %2>").arg(doc::listName(l.kind), names.join(QStringLiteral(", "))));
        });

    py::class_<DocumentState, DocumentPtr>(m, "Document", "A Keyswarm document (.keyswarm).")
        .def_property_readonly("sources", [](const DocumentPtr& d) { return ItemList{d, ItemKind::Source}; })
        .def_property_readonly("forces", [](const DocumentPtr& d) { return ItemList{d, ItemKind::Force}; })
        .def_property_readonly("shapes", [](const DocumentPtr& d) { return ItemList{d, ItemKind::Shape}; })
        .def_property_readonly("keyframes", [](const DocumentPtr& d) { return ItemList{d, ItemKind::Keyframe}; })
        .def_property_readonly("obstacles", [](const DocumentPtr& d) { return ItemList{d, ItemKind::Obstacle}; })
        .def_property_readonly("settings", [](const DocumentPtr& d) { return ItemRef{d, ItemKind::Settings, 0, {}}; })
        .def_property_readonly("export_settings", [](const DocumentPtr& d) { return ItemRef{d, ItemKind::ExportSettings, 0, {}}; })
        .def_property_readonly("path", [](const DocumentPtr& d) -> py::object {
            return d->path.isEmpty() ? py::object(py::none()) : py::object(toPy(d->path));
        })
        .def("get", [](const DocumentPtr& d, const std::string& path) {
            const doc::FieldAddress a = doc::resolveFieldPath(d->scene, QString::fromStdString(path));
            return toPython(doc::fieldJson(d->scene, a.kind, a.id, *a.field));
        }, py::arg("path"), "The value of a field named by a path: forces[turbulence].strength, settings.look.exposure, seed.")
        .def("set", [](const DocumentPtr& d, const std::string& path, const py::object& value) {
            const doc::FieldAddress a = doc::resolveFieldPath(d->scene, QString::fromStdString(path));
            doc::setFieldJson(d->scene, a.kind, a.id, *a.field, toJson(value, a.jsonPath));
        }, py::arg("path"), py::arg("value"), "Sets a field named by a path, with the file reader's checks.")
        .def("save", [](const DocumentPtr& d, const std::string& file) {
            const QFileInfo info(QString::fromStdString(file));
            doc::Scene scene = d->scene;
            doc::makeAssetPathsAbsolute(scene, d->baseDir);
            doc::makeAssetPathsRelative(scene, info.absoluteDir());
            doc::SceneWriter::writeFile(scene, info.absoluteFilePath());
            d->scene = std::move(scene);
            d->baseDir = info.absoluteDir();
            d->path = info.absoluteFilePath();
        }, py::arg("path"), "Writes the document (atomically: the old file stays whole when anything fails).")
        .def("to_json", [](const DocumentPtr& d) { return toPy(QString::fromUtf8(doc::SceneWriter::write(d->scene))); },
             "The document as the file's JSON text.")
        .def("copy", [](const DocumentPtr& d) { return std::make_shared<DocumentState>(*d); },
             "An independent copy (for variations).")
        .def("validate", [](const DocumentPtr& d) {
            ensureApplication();
            doc::checkScene(d->scene);
            simulationOf(d, 1); // imports every asset and runs the engine's own checks
        }, "Everything `keyswarm validate` checks; raises DocumentError for the first problem.")
        .def("simulate", [](const DocumentPtr& d, int threads) { return simulationOf(d, threads); },
             py::arg("threads") = 1, "A simulation of the document as it is now (later edits do not change it).")
        .def("__repr__", [](const DocumentPtr& d) {
            return toPy(QStringLiteral("<keyswarm.Document %1>").arg(d->path.isEmpty() ? QStringLiteral("(new)") : d->path));
        });

    m.def("open", &openDocument, py::arg("path"), "Reads a .keyswarm file (DocumentError naming the JSON path of the first problem).");
    m.def("loads", [](const std::string& text) {
        auto state = std::make_shared<DocumentState>();
        state->scene = doc::SceneReader::read(QByteArray::fromStdString(text));
        state->baseDir = QDir::current();
        return state;
    }, py::arg("text"), "A document from its JSON text (assets resolve against the current folder).");
    m.def("new", [](const std::string& templateName, const std::string& text, std::uint64_t particles) {
        auto state = std::make_shared<DocumentState>();
        doc::TemplateOptions options;
        options.text = QString::fromStdString(text);
        options.particles = particles;
        state->scene = doc::makeTemplate(templateKind(templateName), options);
        state->baseDir = QDir::current();
        return state;
    }, py::arg("template") = "empty", py::arg("text") = "Hello", py::arg("particles") = 6000,
        "A new document from a template: smoke-forms-text, sand-pours-into-shape, image-dissolve-and-reform, "
        "morph-a-to-b, million-particles, empty.");
    m.def("example", [](const std::string& name) {
        auto state = std::make_shared<DocumentState>();
        state->scene = doc::exampleScene(QString::fromStdString(name));
        state->baseDir = doc::exampleDir();
        return state;
    }, py::arg("name"), "A bundled example: howdy, letter-s, image-morph, morph-square-triangle, obstacles, torus.");
    m.def("examples", [] {
        py::list out;
        for (const QString& n : doc::exampleNames())
            out.append(toPy(n));
        return out;
    });
}

} // namespace ks::python
