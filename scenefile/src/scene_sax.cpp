#include "scene_sax.hpp"

#include <string>
#include <utility>
#include <vector>

namespace lanecast::scenefile::detail {
namespace {

/// "[json.exception.parse_error.101] parse error at line 3, column 6: syntax error ..." →
/// "line 3, column 6: syntax error ...".
std::string tidy_json_message(std::string message) {
    const auto bracket = message.find("] ");
    if (message.starts_with("[json.exception.") && bracket != std::string::npos) message.erase(0, bracket + 2);
    if (message.starts_with("parse error at ")) message.erase(0, 15);
    return message;
}

/// Builds the document as nlohmann's DOM parser does, with the object being filled as its own
/// key set (a duplicate is found in O(log keys)), and streams the elements of "objects".
class SceneSax final : public nlohmann::json_sax<Json> {
public:
    SceneSax(Json& root, std::uint64_t max_objects, const ElementSink& sink)
        : root_(root), max_objects_(max_objects), sink_(sink) {}

    bool null() override { return put(Json(nullptr)); }
    bool boolean(bool v) override { return put(Json(v)); }
    bool number_integer(number_integer_t v) override { return put(Json(v)); }
    bool number_unsigned(number_unsigned_t v) override { return put(Json(v)); }
    bool number_float(number_float_t v, const string_t&) override { return put(Json(v)); }
    bool string(string_t& v) override { return put(Json(std::move(v))); }
    bool binary(binary_t& v) override { return put(Json(std::move(v))); }

    bool start_object(std::size_t) override { return open(Json::object()); }
    bool start_array(std::size_t) override {
        const bool is_objects = stack_.size() == 1 && key_is_objects_;
        if (!open(Json::array())) return false;
        if (is_objects) objects_ = stack_.back();
        return true;
    }
    bool end_object() override { return close(); }
    bool end_array() override { return close(); }

    bool key(string_t& k) override {
        auto& members = stack_.back()->get_ref<Json::object_t&>();
        if (stack_.size() == 1) key_is_objects_ = k == "objects";
        const auto [it, fresh] = members.try_emplace(std::move(k));  // k is kept when not inserted
        if (!fresh) return fail("duplicate key " + json_quoted(k));
        slot_ = &it->second;
        return true;
    }

    bool parse_error(std::size_t, const std::string&, const Json::exception& e) override {
        return fail(tidy_json_message(e.what()));
    }

    [[nodiscard]] const std::string& error() const { return error_; }
    [[nodiscard]] std::size_t streamed() const { return streamed_; }

private:
    bool fail(std::string message) {
        error_ = std::move(message);
        return false;
    }

    /// Adds `v` where the next value goes: the root, the open array, or the key just read.
    Json* place(Json&& v) {
        if (stack_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Json& parent = *stack_.back();
        if (!parent.is_array()) {
            *slot_ = std::move(v);
            return slot_;
        }
        auto& elements = parent.get_ref<Json::array_t&>();
        elements.push_back(std::move(v));
        return &elements.back();
    }

    /// Refuses element max_objects of "objects" before building it.
    bool within_limit() {
        if (stack_.empty() || stack_.back() != objects_ || streamed_ < max_objects_) return true;
        return fail(object_limit_error(max_objects_));
    }

    /// If the value just completed is an element of "objects", hands it to the sink and drops it.
    void stream_completed() {
        if (stack_.empty() || stack_.back() != objects_) return;
        auto& elements = objects_->get_ref<Json::array_t&>();
        sink_(elements.back(), streamed_++);
        elements.clear();
    }

    bool put(Json&& v) {
        if (!within_limit()) return false;
        place(std::move(v));
        stream_completed();
        return true;
    }

    bool open(Json&& container) {
        if (!within_limit()) return false;
        // A pointer into the parent stays valid: nothing is added to the parent while it is open.
        stack_.push_back(place(std::move(container)));
        return true;
    }

    bool close() {
        stack_.pop_back();
        stream_completed();
        return true;
    }

    Json& root_;
    const std::uint64_t max_objects_;
    const ElementSink& sink_;
    std::vector<Json*> stack_;      ///< the open arrays and objects, outermost first
    Json* slot_ = nullptr;          ///< the value of the key just read, in the innermost open object
    Json* objects_ = nullptr;       ///< the top-level "objects" array, once open
    bool key_is_objects_ = false;   ///< the last top-level key read was "objects"
    std::size_t streamed_ = 0;
    std::string error_;
};

}  // namespace

std::string object_limit_error(std::uint64_t max_objects) {
    return "objects: more than the limit of " + std::to_string(max_objects) + " objects";
}

StreamedDocument parse_streamed(std::string_view text, std::uint64_t max_objects, const ElementSink& sink) {
    StreamedDocument doc;
    SceneSax sax(doc.root, max_objects, sink);
    if (!Json::sax_parse(text.begin(), text.end(), &sax)) throw FieldError{sax.error()};
    doc.streamed = sax.streamed();
    return doc;
}

}  // namespace lanecast::scenefile::detail
